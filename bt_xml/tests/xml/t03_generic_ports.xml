<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial 03, "Ports with generic types". -->
<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
        <Sequence name="root">
            <CalculateGoal goal="{GoalPosition}" />
            <PrintTarget   target="{GoalPosition}" />
            <Script        code=" OtherGoal:='-1;3' " />
            <PrintTarget   target="{OtherGoal}" />
        </Sequence>
    </BehaviorTree>

    <TreeNodesModel>
        <Action ID="CalculateGoal">
            <output_port name="goal" type="Position2D"/>
        </Action>
        <Action ID="PrintTarget">
            <input_port name="target" type="Position2D"/>
        </Action>
    </TreeNodesModel>
</root>
