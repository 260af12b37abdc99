kage_test(scene_tests LABELS unit SOURCES RegistryTest.cpp TemplateTest.cpp EntityManagerTest.cpp ConsoleTest.cpp
          CommandCheckTest.cpp
          ModuleTest.cpp PackageRulesTest.cpp LIBS kage_engine)
if(TARGET scene_tests)
    add_dependencies(scene_tests kage_module_ReferenceExample)
endif()
