#pragma once
// Reading the reference CSV files of the colour tests.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace iamatree::color::test_util {

// Rows of a CSV file as strings; comment lines (#) and the header are skipped.
inline std::vector<std::vector<std::string>> read_csv(const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(path);
    std::string line;
    bool header = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        if (!header) {
            header = true;
            continue;
        }
        std::vector<std::string> fields;
        std::stringstream ss(line);
        std::string f;
        while (std::getline(ss, f, ',')) fields.push_back(f);
        rows.push_back(fields);
    }
    return rows;
}

}  // namespace iamatree::color::test_util
