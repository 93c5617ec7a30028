#pragma once
// The paper's Figures 14-15 as gnuplot charts: per emotion, mean valence and arousal (bars with
// 95 % CI error bars) for each chunk x condition and all chunks pooled.
#include <filesystem>
#include <string>

#include "core/plot_files.h"

namespace iamatree::study {

struct Design;
struct StudyAnalysis;

// Writes valence_arousal_<emotion>.{dat,gp,png,pdf} into out_dir. The images are drawn under
// temporary names and renamed only when complete (PNG ends with an IEND chunk, PDF with
// %%EOF): gnuplot exits 0 even when cairo fails to write.
void write_valence_arousal_charts(const Design& d, const StudyAnalysis& a,
                                  const std::filesystem::path& out_dir);

// png_complete / pdf_complete: core/plot_files.h.

}  // namespace iamatree::study
