# The striker as state machines (trees/striker_fsm.xml): the same play as striker.yaml.
role: Striker
behavior: ../trees/striker_fsm.xml
