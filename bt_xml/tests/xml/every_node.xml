<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="Everything">
    <!-- Every node the importer maps, with guards and hooks. -->
    <BehaviorTree ID="Everything">
        <Sequence name="everything" _onHalted="halted := true">
            <SequenceWithMemory>
                <Action ID="Charge" level="{battery}"/>
                <Condition ID="IsSafe" _skipIf="!armed"/>
            </SequenceWithMemory>
            <ReactiveFallback _while="armed">
                <IsSafe/>
                <ReactiveSequence>
                    <AlwaysSuccess/>
                    <Sleep msec="250"/>
                </ReactiveSequence>
            </ReactiveFallback>
            <Parallel success_count="-1" failure_count="2">
                <Patrol speed="1.5" laps="3"/>
                <Patrol speed="{speed}" laps="{laps}"/>
                <AlwaysFailure/>
            </Parallel>
            <ParallelAll max_failures="1">
                <ScriptCondition code="battery &gt; 20 &amp;&amp; !armed"/>
                <Script code="count += 1; done := false"/>
            </ParallelAll>
            <IfThenElse>
                <IsSafe/>
                <Patrol speed="0.5" laps="1"/>
                <AlwaysFailure/>
            </IfThenElse>
            <WhileDoElse>
                <IsSafe/>
                <AlwaysSuccess/>
            </WhileDoElse>
            <Switch3 variable="{mode}" case_1="idle" case_2="patrol" case_3="charge">
                <AlwaysSuccess/>
                <Patrol speed="1.0" laps="{laps}"/>
                <Action ID="Charge" level="{battery}"/>
                <AlwaysFailure name="unknown mode"/>
            </Switch3>
            <Inverter><AlwaysFailure/></Inverter>
            <ForceSuccess><AlwaysFailure/></ForceSuccess>
            <ForceFailure _onFailure="failures := failures + 1"><AlwaysSuccess/></ForceFailure>
            <Repeat num_cycles="3"><AlwaysSuccess/></Repeat>
            <Repeat num_cycles="-1" _successIf="done"><AlwaysSuccess/></Repeat>
            <RetryUntilSuccessful num_attempts="-1"><IsSafe/></RetryUntilSuccessful>
            <KeepRunningUntilFailure _failureIf="battery &lt; 10"><AlwaysSuccess/></KeepRunningUntilFailure>
            <RunOnce><AlwaysSuccess/></RunOnce>
            <RunOnce then_skip="false" _post="done := true"><AlwaysSuccess/></RunOnce>
            <Delay delay_msec="100"><AlwaysSuccess/></Delay>
            <Timeout msec="2000" _onSuccess="mode := 'idle'"><Sleep msec="10"/></Timeout>
            <SubTree ID="Report" name="report" _autoremap="true"/>
        </Sequence>
    </BehaviorTree>

    <BehaviorTree ID="Report">
        <Log text="done" done="{done}"/>
    </BehaviorTree>

    <TreeNodesModel>
        <Action ID="Charge">
            <input_port name="level" type="int"/>
        </Action>
        <Condition ID="IsSafe"/>
        <Action ID="Patrol">
            <input_port name="speed" type="double"/>
            <input_port name="laps" type="unsigned int"/>
        </Action>
        <Action ID="Log">
            <input_port name="text"/>
            <inout_port name="done" type="bool"/>
        </Action>
    </TreeNodesModel>
</root>
