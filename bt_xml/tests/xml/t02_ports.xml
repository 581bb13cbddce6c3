<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial 02, "Blackboard and ports". -->
<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
       <Sequence name="root_sequence">
           <SaySomething     message="hello" />
           <ThinkWhatToSay   text="{the_answer}"/>
           <SaySomething     message="{the_answer}" />
       </Sequence>
    </BehaviorTree>

    <TreeNodesModel>
        <Action ID="SaySomething">
            <input_port name="message" type="std::string">What to say</input_port>
        </Action>
        <Action ID="ThinkWhatToSay">
            <output_port name="text" type="std::string"/>
        </Action>
    </TreeNodesModel>
</root>
