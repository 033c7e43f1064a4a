include(GoogleTest)

# What the tests share (tests/common): starting programs, and scenarios from JSON text.
add_subdirectory(common)

# One test executable per layer folder; each folder's CMakeLists declares its tests and labels.
foreach(layer scenario sim store app render report golden sweep python packaging fuzz docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
