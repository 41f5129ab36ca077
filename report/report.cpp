#include "report/report.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/portable_path.hpp"
#include "common/version.hpp"
#include "report/file_hash.hpp"

namespace jointload::report {

namespace {

std::string table_cell(const std::string& text) {
  std::string cell;
  for (const char c : text) {
    if (c == '|')
      cell += "\\|";
    else if (c == '\n')
      cell += ' ';
    else
      cell += c;
  }
  return cell;
}

// Link target for a file written into (or near) the report folder.
std::string link_to(const std::filesystem::path& file, const std::filesystem::path& folder) {
  std::error_code error;
  const auto absolute_file =
      std::filesystem::weakly_canonical(std::filesystem::absolute(file), error);
  const auto absolute_folder =
      std::filesystem::weakly_canonical(std::filesystem::absolute(folder), error);
  if (error) return file.generic_string();
  const auto relative = absolute_file.lexically_relative(absolute_folder);
  if (relative.empty()) return absolute_file.generic_string();
  std::string link = relative.generic_string();
  // Markdown link targets: spaces and parentheses would end the target.
  std::string escaped;
  for (const char c : link) {
    if (c == ' ')
      escaped += "%20";
    else if (c == '(')
      escaped += "%28";
    else if (c == ')')
      escaped += "%29";
    else
      escaped += c;
  }
  return escaped;
}

// Image alt text: plain, without the brackets that would end it.
std::string alt_text(const std::string& marked_up) {
  std::string alt = plot::plain_text(marked_up);
  for (char& c : alt)
    if (c == '[' || c == ']') c = ' ';
  return alt;
}

}  // namespace

RunReport::RunReport(std::string title)
    : title_(std::move(title)), command_(current_command_line()) {}

void RunReport::set_command(std::string command_line) { command_ = std::move(command_line); }

void RunReport::add_input(const std::filesystem::path& file, std::string role) {
  Input input;
  input.file = file;
  input.role = std::move(role);
  input.sha256 = sha256_file_hex(file);
  std::error_code error;
  input.bytes = std::filesystem::file_size(file, error);
  if (error) throw InputError(location(file.string()) + "cannot read");
  inputs_.push_back(std::move(input));
}

void RunReport::add_parameter(std::string name, std::string value) {
  parameters_.emplace_back(std::move(name), std::move(value));
}

void RunReport::add_key_number(std::string quantity, double value, std::string unit,
                               std::string reference, int significant_digits) {
  key_numbers_.push_back(KeyNumber{std::move(quantity),
                                   format_significant(value, significant_digits), std::move(unit),
                                   std::move(reference)});
}

void RunReport::add_figure(const plot::WrittenFigure& figure) { figures_.push_back(figure); }

void RunReport::add_output(const std::filesystem::path& file, std::string description) {
  outputs_.push_back(Output{file, std::move(description)});
}

void RunReport::add_note(std::string paragraph) { notes_.push_back(std::move(paragraph)); }

std::string RunReport::markdown(const std::filesystem::path& folder) const {
  std::ostringstream out;
  out << "# " << title_ << "\n\n";
  out << "jointload " << kVersion;
  if (*kGitCommit) out << " (commit " << kGitCommit << ")";
  out << "\n\n## Command\n\n```sh\n"
      << (command_.empty() ? "(not recorded)" : command_) << "\n```\n";
  if (!inputs_.empty()) {
    out << "\n## Inputs\n\n| file | role | bytes | SHA-256 |\n| --- | --- | ---: | --- |\n";
    for (const Input& input : inputs_)
      out << "| `" << table_cell(portable_path(input.file)) << "` | " << table_cell(input.role)
          << " | " << input.bytes << " | `" << input.sha256 << "` |\n";
  }
  if (!parameters_.empty()) {
    out << "\n## Parameters\n\n| parameter | value |\n| --- | --- |\n";
    for (const auto& [name, value] : parameters_)
      out << "| " << table_cell(name) << " | " << table_cell(value) << " |\n";
  }
  if (!key_numbers_.empty()) {
    out << "\n## Key numbers\n\n| quantity | this run | unit | reference |\n"
           "| --- | ---: | --- | --- |\n";
    for (const KeyNumber& k : key_numbers_)
      out << "| " << table_cell(plot::markdown_text(k.quantity)) << " | " << k.value << " | "
          << table_cell(plot::markdown_text(k.unit)) << " | "
          << table_cell(plot::markdown_text(k.reference)) << " |\n";
  }
  if (!figures_.empty()) {
    out << "\n## Figures\n";
    for (std::size_t i = 0; i < figures_.size(); ++i) {
      const plot::WrittenFigure& f = figures_[i];
      out << "\n### Figure " << i + 1 << ". " << plot::markdown_text(f.title) << "\n\n";
      if (!f.images.empty())
        out << "![" << alt_text(f.title) << "](" << link_to(f.preview(), folder) << ")\n\n";
      if (!f.caption.empty()) out << "*" << plot::markdown_text(f.caption) << "*\n\n";
      std::vector<std::string> links;
      for (const auto& image : f.images)
        if (image != f.preview())
          links.push_back("[" + image.extension().string().substr(1) + "](" +
                          link_to(image, folder) + ")");
      if (f.numbers_csv)
        links.push_back("[numbers (csv)](" + link_to(*f.numbers_csv, folder) + ")");
      for (std::size_t k = 0; k < links.size(); ++k) out << (k ? " · " : "Files: ") << links[k];
      if (!links.empty()) out << "\n";
    }
  }
  if (!outputs_.empty()) {
    out << "\n## Outputs\n\n| file | what |\n| --- | --- |\n";
    for (const Output& o : outputs_)
      out << "| [`" << table_cell(o.file.filename().generic_string()) << "`]("
          << link_to(o.file, folder) << ") | " << table_cell(o.description) << " |\n";
  }
  if (!notes_.empty()) {
    out << "\n## Notes\n";
    for (const auto& note : notes_) out << "\n" << note << "\n";
  }
  return out.str();
}

std::filesystem::path RunReport::write(const std::filesystem::path& folder) const {
  ensure_directory(folder);
  const auto path = folder / "report.md";
  const std::string text = markdown(folder);
  AtomicFile file(path);
  file.stream() << text;
  file.commit();
  return path;
}

std::string shell_quote(const std::vector<std::string>& arguments) {
  std::string line;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& a = arguments[i];
    if (i) line += ' ';
    const bool plain = !a.empty() && a.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789-_./=:,+@%") == std::string::npos;
    if (plain) {
      line += a;
      continue;
    }
    line += '\'';
    for (const char c : a) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

std::string current_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  if (!in) return "";
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> arguments;
  std::string current;
  for (const char c : raw) {
    if (c == '\0') {
      arguments.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) arguments.push_back(current);
  if (!arguments.empty()) arguments[0] = std::filesystem::path(arguments[0]).filename().string();
  return shell_quote(arguments);
}

}  // namespace jointload::report
