role: Striker
behavior: ../trees/striker.xml
