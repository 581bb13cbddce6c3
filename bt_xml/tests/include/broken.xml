<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
    <include path="sub/wrong_port.xml"/>
    <include path="missing.xml"/>
    <include ros_pkg="nav2_bt_navigator" path="behavior_trees/x.xml"/>
    <BehaviorTree ID="Main">
        <SubTree ID="Wrong"/>
    </BehaviorTree>
</root>
