<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial 04, "Reactive and asynchronous behaviors". -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <BehaviorTree ID="MainTree">
        <ReactiveSequence>
            <BatteryOK/>
            <Sequence>
                <SaySomething   message="mission started..." />
                <MoveBase       goal="1;2;3"/>
                <SaySomething   message="mission completed!" />
            </Sequence>
        </ReactiveSequence>
    </BehaviorTree>

    <TreeNodesModel>
        <Condition ID="BatteryOK"/>
        <Action ID="SaySomething">
            <input_port name="message" type="std::string"/>
        </Action>
        <Action ID="MoveBase">
            <input_port name="goal" type="Pose2D"/>
        </Action>
    </TreeNodesModel>
</root>
