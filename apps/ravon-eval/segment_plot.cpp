#include "segment_plot.hpp"

#include <cstdio>

#include "plots/gnuplot.hpp"
#include "plots/script.hpp"
#include "plots/text_file.hpp"

namespace ravon::eval {
namespace {

std::string segment_csv(const std::vector<SegmentLengthError>& errors) {
  std::string csv = "length_m,segments,translation_percent,rotation_deg_per_m\n";
  for (const SegmentLengthError& e : errors) {
    char row[128];
    std::snprintf(row, sizeof row, "%.2f,%d,%.4f,%.6f\n", e.length_m, e.segments, e.translation_percent,
                  e.rotation_deg_per_m);
    csv += row;
  }
  return csv;
}

// Which lengths were taken, for the plot's title.
std::string lengths_note(double path_length_m) {
  if (path_length_m >= 100) return "KITTI segment lengths 100-800 m";
  char note[128];
  std::snprintf(note, sizeof note, "segments of 10-80 %% of the %.1f m path (shorter than KITTI's 100 m)",
                path_length_m);
  return note;
}

std::string segment_script(const std::filesystem::path& png, const std::string& title, double path_length_m) {
  const std::string csv = plots::string_literal(plots::sibling(png.filename(), ".csv").string());
  return plots::script_preamble(png, 1000, 700) + "set multiplot layout 2,1 title " +
         plots::string_literal(title + ": relative pose error per segment length, " +
                               lengths_note(path_length_m)) +
         "\n"
         "set grid\n"
         "unset key\n"
         "set lmargin 12  # the panels' axes line up\n"
         "set xlabel 'segment length [m]'\n"
         "set ylabel 'translation error [%]'\n"
         "plot " +
         csv +
         " using 'length_m':'translation_percent' with linespoints lw 2 pt 7 lc rgb '#0072b2'\n"
         "set ylabel 'rotation error [deg/m]'\n"
         "plot " +
         csv +
         " using 'length_m':'rotation_deg_per_m' with linespoints lw 2 pt 7 lc rgb '#d55e00'\n"
         "unset multiplot\n";
}

}  // namespace

hal::Status write_segment_errors(const std::filesystem::path& png, const Trajectory& estimate,
                                 const Trajectory& truth, double path_length_m, const std::string& title) {
  const std::vector<SegmentLengthError> errors =
      segment_errors(estimate, truth, segment_lengths(path_length_m));
  if (errors.empty()) {
    return hal::make_error(
        hal::ErrorCode::kInvalidData,
        png.string() + ": the ground truth holds no segment to measure (it does not move)");
  }
  if (auto csv = plots::write_text_file(plots::sibling(png, ".csv"), segment_csv(errors)); !csv) return csv;
  return plots::render(plots::sibling(png, ".gp"), segment_script(png, title, path_length_m));
}

}  // namespace ravon::eval
