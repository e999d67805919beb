<?xml version="1.0" encoding="UTF-8"?>
<!-- Uses the Lua skill of this folder (cli_lua_skill_in_a_tree). -->
<root BTCPP_format="4" main_tree_to_execute="TurnTest">
  <BehaviorTree ID="TurnTest">
    <TurnInPlace rate="0.8" seconds="0.2"/>
  </BehaviorTree>
</root>
