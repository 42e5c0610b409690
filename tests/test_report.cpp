// The bench's outputs: Pareto marks per group, CSV rows, the Markdown note on reference views.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "bench/report.h"
#include "tests/test_util.h"

using namespace tcvol::bench;

namespace {

Row row(const std::string& ds, bool shading, const std::string& name, double ms, double psnr) {
  Row r;
  r.dataset = ds;
  r.width = r.height = 64;
  r.shading = shading;
  r.group = "ladder";
  r.config = name;
  r.medianMs = ms;
  r.psnr = psnr;
  r.threads = 2;
  return r;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Report, FrontsArePerDatasetSizeAndShading) {
  std::vector<Row> rows = {row("a", false, "slow good", 10, 50), row("a", false, "fast bad", 1, 30),
                           row("a", false, "dominated", 12, 40), row("a", true, "only shaded", 100, 10)};
  markParetoFronts(rows);
  EXPECT_TRUE(rows[0].front);
  EXPECT_TRUE(rows[1].front);
  EXPECT_FALSE(rows[2].front);
  EXPECT_TRUE(rows[3].front);  // alone in its group, though slower and worse than everything else
}

TEST(Report, WritesEveryOutput) {
  BenchResults r;
  r.config = quickConfig();
  r.config.outDir = (tcvol::test::outputDir() / "bench-report").string();
  std::filesystem::remove_all(r.config.outDir);
  r.rows = {row("efield", false, "brute", 20, 60), row("efield", false, "+ERT", 5, 45)};
  r.threadRows.push_back({"efield", "+SIMD", 64, 64, false, 9, 5, 0.9, 45, 45});
  r.peerRows.push_back({"volpack", "efield", 256, 256, false, 1, 8, 0.4, 0.5, 4, 38, 0.01, 0.2, "+SIMD", 3, 45, 7.5, 3});
  r.notes.push_back("skipped ch2: no reader");
  markParetoFronts(r.rows);
  writeReports(r);
  const std::filesystem::path d(r.config.outDir);
  const std::string csv = slurp(d / "rows.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header + 2 rows
  EXPECT_NE(csv.find("efield,64,64,0,ladder,\"+ERT\""), std::string::npos);
  const std::string md = slurp(d / "bench.md");
  EXPECT_NE(md.find("computed on the 3 reference views only"), std::string::npos);
  EXPECT_NE(md.find("| +ERT | 2 | 5.00 |"), std::string::npos);
  EXPECT_NE(md.find("skipped ch2"), std::string::npos);
  EXPECT_NE(md.find("| volpack | efield |"), std::string::npos);
  EXPECT_NE(slurp(d / "pareto.svg").find("<svg"), std::string::npos);
  EXPECT_NE(slurp(d / "threads.csv").find("0.9000"), std::string::npos);
  EXPECT_NE(slurp(d / "peers.csv").find("volpack,efield,256,256"), std::string::npos);
}
