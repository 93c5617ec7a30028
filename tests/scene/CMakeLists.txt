include(trees.cmake OPTIONAL)
include(rendering.cmake OPTIONAL)
