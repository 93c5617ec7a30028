#include "image/png_writer.h"

#include "image/display_image_writer.h"

namespace iamatree::image {

void write_png(const Film& film, const std::filesystem::path& path, const ViewTransform& view,
               const std::string& software, const std::string& content_hash) {
    DisplayImageOptions o;
    o.view = view;
    o.software = software;
    o.content_hash = content_hash;
    write_display_image(film, path, o);
}

}  // namespace iamatree::image
