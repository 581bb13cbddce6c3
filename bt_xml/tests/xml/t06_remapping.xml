<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial 06, "Remapping ports of SubTrees". -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Script code=" move_goal:='1;2;3' " />
            <SubTree ID="MoveRobot" target="{move_goal}" result="{move_result}" />
            <SaySomething message="{move_result}"/>
        </Sequence>
    </BehaviorTree>

    <BehaviorTree ID="MoveRobot">
        <Fallback>
            <Sequence>
                <MoveBase  goal="{target}"/>
                <Script code=" result:='goal reached' " />
            </Sequence>
            <ForceFailure>
                <Script code=" result:='error' " />
            </ForceFailure>
        </Fallback>
    </BehaviorTree>

    <TreeNodesModel>
        <Action ID="SaySomething">
            <input_port name="message" type="std::string"/>
        </Action>
        <Action ID="MoveBase">
            <input_port name="goal" type="Pose2D"/>
        </Action>
    </TreeNodesModel>
</root>
