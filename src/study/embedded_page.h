#pragma once
// The rating page (src/study/page/*), compiled in by src/study/page.cmake so `study make` can
// write it into a study folder from any working directory.
#include <string_view>
#include <vector>

namespace iamatree::study {

struct EmbeddedPageFile {
    const char* name;  // "index.html"
    std::string_view contents;
};

const std::vector<EmbeddedPageFile>& embedded_page_files();

}  // namespace iamatree::study
