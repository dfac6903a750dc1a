#include "read_helpers.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {
namespace {

constexpr EnumNames<CalibrationFormat, 3> kFormats{{{"kitti", CalibrationFormat::kKitti},
                                                    {"asl", CalibrationFormat::kAsl},
                                                    {"opencv", CalibrationFormat::kOpenCv}}};

}  // namespace

void read_calibration(YamlSection section, const std::filesystem::path& base_dir,
                      CalibrationFile& calibration) {
  const bool format_read = read_enum(section, "format", calibration.format, kFormats, true);
  read_path(section, "path", base_dir, calibration.path, true);
  if (format_read && calibration.format == CalibrationFormat::kKitti) {
    std::vector<int> size;
    if (section.required("image_size", size)) {
      if (size.size() == 2 && size[0] > 0 && size[1] > 0) {
        calibration.width = size[0];
        calibration.height = size[1];
      } else {
        section.error("image_size", "expected [width, height], both positive");
      }
    }
  }
  section.finish();
}

}  // namespace ravon::rig::detail
