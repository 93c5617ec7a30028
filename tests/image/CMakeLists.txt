# Tests for src/image/ (one file per unit). OIIO is used to read the written files back.
iat_add_tests(image
  SOURCES exr_writer_test.cpp filter_test.cpp view_transform_test.cpp
  DEPS iamatree::image OpenImageIO::OpenImageIO)
