# kage_ai: sense-react state machines (SSMap), the senses and states library, agents.
# The table language (loading, validation, semantics, the tester's traces) needs only core and
# io; the components need scene.
kage_library(kage_ai
    SOURCES Library.cpp BuiltinLibrary.cpp SenseReactTable.cpp TableSet.cpp Validation.cpp StateMachine.cpp
            SenseTrace.cpp AgentBrain.cpp Agent.cpp AgentSystem.cpp PatrolRoute.cpp Module.cpp
    PUBLIC kage_io kage_scene)
