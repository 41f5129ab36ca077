#include "report/report.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "common/error.hpp"
#include "common/version.hpp"
#include "report/file_hash.hpp"

namespace jointload::report {
namespace {

namespace fs = std::filesystem;

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// FIPS 180-2 Appendix B examples, plus the empty message.
TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, FileHashEqualsTheHashOfItsBytes) {
  std::string message;
  for (int i = 0; i < 200000; ++i) message += static_cast<char>((i * 7919) % 256);  // > 1 chunk
  const std::string one_shot = sha256_hex(message);
  const fs::path file = fs::temp_directory_path() / "jointload_sha256_test.bin";
  { std::ofstream(file, std::ios::binary) << message; }
  EXPECT_EQ(sha256_file_hex(file), one_shot);
  fs::remove(file);
  EXPECT_THROW(sha256_file_hex("/nonexistent/jointload.bin"), InputError);
}

TEST(RunReport, ListsCommandVersionInputHashesNumbersAndFigures) {
  const fs::path folder = fs::temp_directory_path() / "jointload_report_test";
  fs::remove_all(folder);
  fs::create_directories(folder / "figures");
  const fs::path input = folder / "kinematics.csv";
  { std::ofstream(input, std::ios::binary) << "abc"; }

  plot::LineFigure fig;
  fig.title = "Quadriceps force";
  fig.caption = "F_{Q} along the quadriceps tendon.";
  fig.add_panel("Flexion angle (deg)", "Force (BW)").add_series("F_{Q}", {0, 60, 120}, {1, 3, 6});
  plot::FigureOptions options;
  options.set_pixel_size(300, 200);
  const plot::WrittenFigure written =
      plot::write_figure(fig, folder / "figures" / "quadriceps", options);

  RunReport report("jointload inverse: test | run");
  report.set_command("jointload inverse --subject 'my subject'");
  report.add_input(input, "kinematics");
  report.add_parameter("frames", "61");
  report.add_key_number("Peak F_{Q}", 6.0123456, "BW", "Outten 2005: ~6.0 BW");
  report.add_figure(written);
  report.add_output(folder / "loads.csv", "loads per frame");
  report.add_note("Hip torques exceed 0.1 BW m after 112 deg.");
  const fs::path path = report.write(folder);
  EXPECT_EQ(path, folder / "report.md");
  EXPECT_FALSE(fs::exists(folder / "report.md.partial"));
  const std::string md = file_text(path);
  EXPECT_EQ(md.rfind("# jointload inverse: test | run\n", 0), 0u);
  EXPECT_NE(md.find(std::string("jointload ") + kVersion), std::string::npos);
  EXPECT_NE(md.find("jointload inverse --subject 'my subject'"), std::string::npos);
  // "abc" hashes to the FIPS 180-2 vector.
  EXPECT_NE(md.find("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"),
            std::string::npos);
  EXPECT_NE(md.find("| 3 |"), std::string::npos);  // bytes
  EXPECT_NE(md.find("| Peak F<sub>Q</sub> | 6.012 | BW | Outten 2005: ~6.0 BW |"),
            std::string::npos);
  EXPECT_NE(md.find("![Quadriceps force](figures/quadriceps.png)"), std::string::npos);
  EXPECT_NE(md.find("*F<sub>Q</sub> along the quadriceps tendon.*"), std::string::npos);
  EXPECT_NE(md.find("[svg](figures/quadriceps.svg)"), std::string::npos);
  EXPECT_NE(md.find("[numbers (csv)](figures/quadriceps.csv)"), std::string::npos);
  EXPECT_NE(md.find("[`loads.csv`](loads.csv)"), std::string::npos);
  EXPECT_NE(md.find("112 deg"), std::string::npos);
  // Same inputs, same bytes: the report has no timestamp.
  EXPECT_EQ(report.markdown(folder), md);
  EXPECT_THROW(report.add_input(folder / "missing.csv"), InputError);
}

TEST(RunReport, CommandLineQuotingAndOwnProcess) {
  EXPECT_EQ(shell_quote({"jointload", "inverse", "--out=a/b", "two words", "it's", ""}),
            "jointload inverse --out=a/b 'two words' 'it'\\''s' ''");
  const std::string own = current_command_line();
  const std::string program = fs::read_symlink("/proc/self/exe").filename().string();
  EXPECT_EQ(own.rfind(program, 0), 0u) << own;
}

}  // namespace
}  // namespace jointload::report
