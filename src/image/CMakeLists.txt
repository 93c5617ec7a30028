iat_add_module(image
  DEPS iamatree::core
  PRIVATE_DEPS OpenImageIO::OpenImageIO)
