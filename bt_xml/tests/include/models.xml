<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
    <TreeNodesModel>
        <Action ID="Say">
            <input_port name="message" type="std::string"/>
        </Action>
    </TreeNodesModel>
</root>
