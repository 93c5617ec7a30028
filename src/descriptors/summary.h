#pragma once
// Per-descriptor statistics of a table (`<stem>.summary.json`): mean, std (population), min,
// max, p5, p95 over the finite frames, plus the analysis settings that produced them.
#include <string>
#include <vector>

#include "descriptors/analysis.h"
#include "descriptors/descriptor_table.h"

namespace iamatree::descriptors {

struct Stats {
    double mean = 0, std = 0, min = 0, max = 0, p5 = 0, p95 = 0;
    int count = 0;  // finite frames
};

// Linear interpolation between closest ranks (numpy's default): p in [0, 100], sorted input.
double percentile_sorted(const std::vector<double>& sorted, double p);
Stats stats_of(const std::vector<double>& values);  // NaN and ±inf skipped

// JSON text: {"format":"iamatree-descriptor-summary","version":1,"source","rate_hz","frames",
// "interpolant":"natural cubic spline","options":{...},"descriptors":{name:{mean,std,...}}}
std::string summary_json(const DescriptorTable& t, const std::string& source,
                         const AnalysisOptions& o);

}  // namespace iamatree::descriptors
