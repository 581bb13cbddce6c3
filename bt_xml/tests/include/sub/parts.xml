<?xml version="1.0" encoding="UTF-8"?>
<!-- Included by main.xml; includes a file of its parent folder, and main.xml back. -->
<root BTCPP_format="4" main_tree_to_execute="Part">
    <include path="../models.xml"/>
    <include path="../main.xml"/>
    <BehaviorTree ID="Part">
        <Say message="part"/>
    </BehaviorTree>
</root>
