role: Defender
behavior: ../trees/defender.xml
