<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial 05, "Compose behaviors using Subtrees". -->
<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Fallback>
                <Inverter>
                    <IsDoorClosed/>
                </Inverter>
                <SubTree ID="DoorClosed"/>
            </Fallback>
            <PassThroughDoor/>
        </Sequence>
    </BehaviorTree>

    <BehaviorTree ID="DoorClosed">
        <Fallback>
            <OpenDoor/>
            <RetryUntilSuccessful num_attempts="5">
                <PickLock/>
            </RetryUntilSuccessful>
            <SmashDoor/>
        </Fallback>
    </BehaviorTree>

    <TreeNodesModel>
        <Condition ID="IsDoorClosed"/>
        <Action ID="PassThroughDoor"/>
        <Action ID="OpenDoor"/>
        <Action ID="PickLock"/>
        <Action ID="SmashDoor"/>
    </TreeNodesModel>
</root>
