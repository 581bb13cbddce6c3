<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial 01, "Your first behavior tree". -->
<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
        <Sequence name="root_sequence">
            <CheckBattery   name="check_battery"/>
            <OpenGripper    name="open_gripper"/>
            <ApproachObject name="approach_object"/>
            <CloseGripper   name="close_gripper"/>
        </Sequence>
    </BehaviorTree>

    <TreeNodesModel>
        <Condition ID="CheckBattery"/>
        <Action ID="OpenGripper"/>
        <Action ID="ApproachObject"/>
        <Action ID="CloseGripper"/>
    </TreeNodesModel>
</root>
