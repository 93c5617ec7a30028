# Film, reconstruction filters, view transforms and EXR/PNG I/O. OIIO stays private: no other
# module sees an OIIO type.
iat_add_module(image
  SOURCES film.cpp filter.cpp exr_writer.cpp png_writer.cpp view_transform.cpp ocio_view.cpp display_image_writer.cpp image_reader.cpp image_output.cpp
          image_header.cpp tiff_description.cpp
          convolve.cpp metrics.cpp flip.cpp rgb_image_io.cpp mosaic.cpp display_frame.cpp pixel_hash.cpp image_check.cpp
  DEPS iamatree::core
  PRIVATE_DEPS OpenImageIO::OpenImageIO)
