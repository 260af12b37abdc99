# The engine, bottom layer first: one folder = one CMake target = one namespace. A new layer is
# added to this list (and to tests/layering/levels.txt) in the change that creates it.
foreach(layer IN ITEMS core io scene geometry lighting cutting physics ai audio render gameplay engine app)
    add_subdirectory(${layer})
endforeach()
