role: Goalkeeper
behavior: ../trees/goalkeeper.xml
