<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
    <include path="../models.xml"/>
    <BehaviorTree ID="Wrong">
        <Say text="hi"/>
    </BehaviorTree>
</root>
