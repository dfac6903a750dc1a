#pragma once
// Pieces of the gnuplot scripts that the plots write.
#include <filesystem>
#include <string>
#include <string_view>

namespace ravon::plots {

// The lines a plot's script starts with: how to draw it again, a `width` x `height` PNG named as `png`
// (its folder dropped: the script runs beside it), and CSV input whose first row names the columns.
std::string script_preamble(const std::filesystem::path& png, int width, int height);

// A gnuplot string literal. Single quotes take everything literally but a doubled single quote.
std::string string_literal(std::string_view text);

// `file` with its extension replaced: the CSV and the script of a plot are named after its PNG.
std::filesystem::path sibling(const std::filesystem::path& file, std::string_view extension);

}  // namespace ravon::plots
