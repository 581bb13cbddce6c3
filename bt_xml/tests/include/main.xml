<?xml version="1.0" encoding="UTF-8"?>
<!-- The main document: its subtree comes from an included file. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
    <include path="sub/parts.xml"/>
    <BehaviorTree ID="Main">
        <Sequence>
            <SubTree ID="Part"/>
            <Say message="done"/>
        </Sequence>
    </BehaviorTree>
</root>
