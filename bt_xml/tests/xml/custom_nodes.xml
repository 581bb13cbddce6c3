<?xml version="1.0" encoding="UTF-8"?>
<!-- Custom control nodes and decorators, declared in the model as nav2 declares its own. -->
<root BTCPP_format="4" main_tree_to_execute="Patrol">
    <BehaviorTree ID="Patrol">
        <Turns name="turns">
            <Throttle hz="2.5">
                <Scan range="{range}"/>
            </Throttle>
            <Retrying number_of_retries="3">
                <MoveTo goal="{goal}" speed="0.5"/>
                <ClearCostmap/>
            </Retrying>
            <Follow target="{goal}" distance="1.5" reached="{reached}">
                <MoveTo goal="{goal}"/>
            </Follow>
        </Turns>
    </BehaviorTree>

    <TreeNodesModel>
        <Control ID="Turns"/>
        <Control ID="Retrying">
            <input_port name="number_of_retries" type="int" default="1">Attempts of the first child</input_port>
        </Control>
        <Decorator ID="Throttle">
            <input_port name="hz" type="double" default="1.0">Ticks per second</input_port>
        </Decorator>
        <Decorator ID="Follow">
            <input_port name="target" type="Pose2D"/>
            <input_port name="distance" type="double" default="1.0"/>
            <output_port name="reached" type="bool"/>
        </Decorator>
        <Action ID="Scan">
            <output_port name="range" type="double"/>
        </Action>
        <Action ID="MoveTo">
            <input_port name="goal" type="Pose2D"/>
            <input_port name="speed" type="double"/>
        </Action>
        <Action ID="ClearCostmap"/>
    </TreeNodesModel>
</root>
