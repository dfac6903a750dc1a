#include "plots/script.hpp"

namespace ravon::plots {

std::string script_preamble(const std::filesystem::path& png, int width, int height) {
  const std::string name = png.filename().string();
  const std::string script = sibling(png.filename(), ".gp").string();
  // noenhanced: titles are file names and labels, whose underscores are not subscripts.
  return "# Draws " + name + " from its CSV. Restyle it and run `gnuplot " + script +
         "` in this folder to draw it again.\n"
         "set terminal pngcairo size " +
         std::to_string(width) + "," + std::to_string(height) +
         " noenhanced font 'Sans,11'\n"
         "set output " +
         string_literal(name) +
         "\n"
         "set datafile separator comma\n"
         "set datafile columnheaders\n";
}

std::string string_literal(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\n' || c == '\r') {
      out += ' ';  // a literal cannot span lines
      continue;
    }
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

std::filesystem::path sibling(const std::filesystem::path& file, std::string_view extension) {
  return std::filesystem::path(file).replace_extension(extension);
}

}  // namespace ravon::plots
