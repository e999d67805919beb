role: Player
behavior: ../trees/baseline.xml
