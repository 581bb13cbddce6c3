<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="Npc">
  <!-- An NPC whose moods pick what it does, as bt_xml exports it: an integer -->
  <!-- switch, an enum switch, Rust hooks and a subtree on a part of the context. -->
  <BehaviorTree ID="Npc">
    <Sequence>
      <Switch2 variable="{mood_code}" case_1="1" case_2="2">
        <Shout text="grr"/>
        <Sigh name="calm down"/>
        <AlwaysSuccess/>
      </Switch2>
      <Switch2 variable="{mood}" case_1="Angry" case_2="Calm">
        <Shout text="angry"/>
        <AlwaysSuccess/>
        <AlwaysFailure/>
      </Switch2>
      <!-- #[on_halted(npc.stop())] -->
      <OnHaltedStop>
        <!-- #[on_success(npc.cheer(2))] -->
        <OnSuccessCheer times="2">
          <Patrol/>
        </OnSuccessCheer>
      </OnHaltedStop>
      <SubTree ID="UseItems" inventory="{inventory}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="UseItems">
    <UseItem slot="{slot}"/>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Shout">
      <input_port name="text" type="std::string"/>
    </Action>
    <Action ID="Sigh"/>
    <Action ID="Patrol"/>
    <!-- `#[on_success]` hook: returns its child's status; after its child succeeds, runs the Rust in the comment before the node. -->
    <Decorator ID="OnSuccessCheer">
      <input_port name="times" type="int"/>
    </Decorator>
    <!-- `#[on_halted]` hook: returns its child's status; when halted while its child runs, or when its running child returns SKIPPED (halted by its `_while`), runs the Rust in the comment before the node. -->
    <Decorator ID="OnHaltedStop"/>
    <Action ID="UseItem">
      <input_port name="slot" type="int"/>
    </Action>
    <SubTree ID="Npc">
      <input_port name="mood_code" type="int" default="{mood_code}"/>
      <input_port name="mood" type="Mood" default="{mood}"/>
    </SubTree>
    <SubTree ID="UseItems">
      <inout_port name="inventory" type="Inventory" default="{inventory}"/>
    </SubTree>
  </TreeNodesModel>
</root>
