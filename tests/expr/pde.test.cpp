// Curve sets and Bloor–Wilson PDE surfaces: exact curves, an independent finite-difference solve,
// factorisations reused, and the reader's rejections.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "toon/expr/curve_set.h"
#include "toon/expr/pde_surface.h"

using namespace toon;

namespace {

const std::string kTemplates = std::string(TOON_SOURCE_DIR) + "/expressions/templates/generic/";

expr::CurveSet neutral() {
  auto s = expr::readCurveSet(kTemplates + "neutral.curves");
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().text()));
  return s.value();
}

// The same span solved with finite differences on an nu × nv grid (13-point stencil of
// (∂uu + a²∂vv)², ghost rows for the derivative conditions, sparse LU), one coordinate.
std::vector<double> finiteDifferences(const std::vector<double>& p0, const std::vector<double>& p1,
                                      const std::vector<double>& d0, const std::vector<double>& d1,
                                      double a, int nu) {
  const int nv = static_cast<int>(p0.size());
  const double h = 1.0 / nu, k = 2.0 * std::numbers::pi / nv;
  const int rows = nu + 3;  // i = -1 .. nu + 1
  auto id = [&](int i, int j) { return (i + 1) * nv + ((j % nv) + nv) % nv; };
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows * nv);
  for (int j = 0; j < nv; ++j) {
    // boundary rows
    t.emplace_back(id(0, j), id(0, j), 1.0);
    b(id(0, j)) = p0[static_cast<size_t>(j)];
    t.emplace_back(id(nu, j), id(nu, j), 1.0);
    b(id(nu, j)) = p1[static_cast<size_t>(j)];
    t.emplace_back(id(-1, j), id(1, j), 1.0 / (2 * h));
    t.emplace_back(id(-1, j), id(-1, j), -1.0 / (2 * h));
    b(id(-1, j)) = d0[static_cast<size_t>(j)];
    t.emplace_back(id(nu + 1, j), id(nu + 1, j), 1.0 / (2 * h));
    t.emplace_back(id(nu + 1, j), id(nu - 1, j), -1.0 / (2 * h));
    b(id(nu + 1, j)) = d1[static_cast<size_t>(j)];
    for (int i = 1; i < nu; ++i) {
      const int r = id(i, j);
      const double a2 = a * a, h4 = h * h * h * h, k4 = k * k * k * k, hk = h * h * k * k;
      const double uu[5] = {1, -4, 6, -4, 1};
      for (int s = -2; s <= 2; ++s) {
        t.emplace_back(r, id(i + s, j), uu[s + 2] / h4);
        t.emplace_back(r, id(i, j + s), a2 * a2 * uu[s + 2] / k4);
      }
      const double second[3] = {1, -2, 1};
      for (int s = -1; s <= 1; ++s)
        for (int q = -1; q <= 1; ++q)
          t.emplace_back(r, id(i + s, j + q), 2 * a2 * second[s + 1] * second[q + 1] / hk);
    }
  }
  Eigen::SparseMatrix<double> m(rows * nv, rows * nv);
  m.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(m);
  const Eigen::VectorXd x = lu.solve(b);
  std::vector<double> out(static_cast<size_t>((nu + 1) * nv));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j < nv; ++j)
      out[static_cast<size_t>(i * nv + j)] = x(id(i, j));
  return out;
}

}  // namespace

TEST_CASE("pde: every surface reproduces its boundary curves to 1e-9, and shared curves meet") {
  const expr::CurveSet set = neutral();
  CHECK(set.curves.size() == 28);
  CHECK(set.patches.size() == 8);
  expr::PdeSolver solver;
  const expr::Surface s = solver.solve(set);
  double worst = 0;
  for (size_t p = 0; p < set.patches.size(); ++p) {
    for (int k = 0; k < 4; ++k) {
      const expr::Curve& c = *set.curve(set.patches[p].curves[static_cast<size_t>(k)]);
      for (int j = 0; j < set.samples; ++j) {
        const glm::dvec3 x =
            expr::evaluate(s.patches[p], k / 3.0, expr::sampleV(j, set.samples, c.closed));
        worst = std::max(worst, glm::length(x - c.points[static_cast<size_t>(j)]));
      }
    }
  }
  CHECK(worst < 1e-9);
  // brows (patch 1) and forehead (patch 0) share curve 3: the grids' edge rows coincide
  const expr::PatchGrid& forehead = s.grids[0];
  const expr::PatchGrid& brows = s.grids[1];
  for (int c = 0; c < forehead.cols; ++c)
    CHECK(glm::length(forehead.at(forehead.rows - 1, c) - brows.at(0, c)) < 1e-9);
}

TEST_CASE("pde: the analytic span agrees with an independent finite-difference solve") {
  // smooth closed boundary data of a few modes, one coordinate at a time
  const int nv = 48;
  std::vector<glm::dvec3> p0(nv), p1(nv), d0(nv), d1(nv);
  for (int j = 0; j < nv; ++j) {
    const double v = 2 * std::numbers::pi * j / nv;
    p0[static_cast<size_t>(j)] = {std::cos(v), 0.3 * std::sin(2 * v), 0.1};
    p1[static_cast<size_t>(j)] = {0.7 * std::cos(v) + 0.1 * std::cos(3 * v), 0.5 * std::sin(v),
                                  0.6};
    d0[static_cast<size_t>(j)] = {0.2 * std::sin(v), 0.1, 0.5 + 0.1 * std::cos(2 * v)};
    d1[static_cast<size_t>(j)] = {-0.1, 0.2 * std::cos(v), 0.4};
  }
  const double a = 0.6;
  expr::PdeSolver solver;
  const expr::SpanSolution span = solver.solveSpan(p0, p1, d0, d1, true, a);
  for (int coord = 0; coord < 3; ++coord) {
    INFO("coordinate " << coord);
    auto take = [&](const std::vector<glm::dvec3>& x) {
      std::vector<double> out;
      for (const glm::dvec3& p : x)
        out.push_back(p[coord]);
      return out;
    };
    double err[2] = {0, 0};
    int level = 0;
    for (int nu : {12, 24}) {
      const std::vector<double> fd =
          finiteDifferences(take(p0), take(p1), take(d0), take(d1), a, nu);
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j < nv; ++j) {
          const double exact = expr::evaluate(span, static_cast<double>(i) / nu,
                                              2 * std::numbers::pi * j / nv)[coord];
          err[level] = std::max(err[level], std::abs(exact - fd[static_cast<size_t>(i * nv + j)]));
        }
      ++level;
    }
    MESSAGE("coordinate " << coord << ": analytic vs finite differences, max difference " << err[0]
                          << " at nu = 12, " << err[1] << " at nu = 24");
    // second order in u: halving h divides the difference by about four; what is left is the
    // finite differences' own error, well under the data's size of one
    CHECK(err[1] < err[0] / 2.5);
    CHECK(err[1] < 2e-3);
  }
}

TEST_CASE("pde: the 4x4 systems are factored once per (a, mode) and reused") {
  const expr::CurveSet set = neutral();
  expr::PdeSolver solver;
  solver.solve(set);
  const size_t once = solver.factorizations();
  // distinct a values × modes: open curves have 33 modes (period 64), closed ones 17 (period 33)
  CHECK(once > 0);
  CHECK(once <= 6 * 33);
  auto joy = expr::readCurveSet(kTemplates + "joy.curves");
  REQUIRE(joy.ok());
  solver.solve(joy.value());
  solver.solve(set);
  CHECK(solver.factorizations() == once);
}

TEST_CASE(
    "curves: a set round-trips through its text; bad files are rejected at file:line:column") {
  const expr::CurveSet set = neutral();
  auto again = expr::parseCurveSet(expr::curveSetText(set), "again.curves");
  REQUIRE(again.ok());
  CHECK(expr::sameLayout(again.value(), set));
  CHECK(glm::length(again.value().curves[5].points[7] - set.curves[5].points[7]) < 1e-8);
  // a patch's a comes back as the same double, however many digits it takes (written with 6
  // decimals, 0.01111…17 came back different and 0.0000001 as 0, which the reader refuses)
  for (double a : {0.0111111111111111117, 1e-7, 1e-300, 10.0}) {
    INFO(a);
    expr::CurveSet small = set;
    small.patches[0].a = a;
    auto back = expr::parseCurveSet(expr::curveSetText(small), "again.curves");
    REQUIRE(back.ok());
    CHECK(back.value().patches[0].a == a);
  }
  auto expect = [](std::string_view text, int line, std::string_view what) {
    auto r = expr::parseCurveSet(text, "bad.curves");
    REQUIRE_FALSE(r.ok());
    INFO(r.error().text());
    CHECK(r.error().file == "bad.curves");
    CHECK(r.error().line == line);
    CHECK(r.error().column >= 1);
    CHECK(r.error().message.find(what) != std::string::npos);
  };
  expect("", 1, "header");
  expect("hello\n", 1, "header");
  expect("toonface-curves 2\n", 1, "format version");
  expect("toonface-curves 1\ncurve 0 open\n", 2, "'samples' must come before");
  expect("toonface-curves 1\nsamples 4\ncurve 0 open\n1 2 3\n1 2\n", 5, "coordinate");
  expect("toonface-curves 1\nsamples 4\ncurve 0 open\n1 2 3\ncurve 1 open\n", 5, "has 1 points");
  expect("toonface-curves 1\nsamples 4\ncurve 0 wavy\n", 3, "'open' or 'closed'");
  expect("toonface-curves 1\nsamples 4\n1 2 3\n", 3, "outside any curve");
  expect("toonface-curves 1\nsamples 4\ncurve 0 open\n1 2e0 3\n", 4, "coordinate");
  expect("toonface-curves 1\nsamples 4\ncurve 0 open\n1 -22222222 3\n", 4, "beyond");
  expect("toonface-curves 1\nsamples 2\n", 2, "samples per curve");
  expect(
      "toonface-curves 1\nsamples 4\ncurve 0 open\n0 0 0\n0 0 0\n0 0 0\n0 0 0\npatch p curves 0 0 "
      "0 9\n",
      8, "curve 9 is not defined");
  expect(
      "toonface-curves 1\nsamples 4\ncurve 0 open\n0 0 0\n0 0 0\n0 0 0\n0 0 0\npatch p a -1 curves "
      "0 0 0 0\n",
      8, "expected a in");
  expect("toonface-curves 1\nsamples 4\ncurve 0 open\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n", 7,
         "no patches");
  expect("toonface-curves 1\nsamples 4\ncurve 0 open\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n", 8,
         "more than 4 points");
}

TEST_CASE("curves: patch and landmark lines are capped, so a set cannot ask for unbounded work") {
  const std::string text = expr::curveSetText(neutral());
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  auto expect = [&](const std::string& extra, int line, std::string_view what) {
    auto r = expr::parseCurveSet(text + extra, "big.curves");
    REQUIRE_FALSE(r.ok());
    INFO(r.error().text());
    CHECK(r.error().line == line);
    CHECK(r.error().column == 1);
    CHECK(r.error().message.find(what) != std::string::npos);
  };
  // 200 more patches (each a PDE solve): the 65th patch of the set is refused
  std::string patches;
  for (int k = 0; k < 200; ++k)
    patches += "patch extra" + std::to_string(k) + " rows 4 curves 0 1 2 3\n";
  expect(patches, lines + 64 - 8 + 1, "more than 64 patches");
  // few patches, but each as fine as allowed: rows × samples summed is capped
  std::string fine;
  for (int k = 0; k < 8; ++k)
    fine += "patch fine" + std::to_string(k) + " rows 256 curves 0 1 2 3\n";
  expect(fine, lines + 8, "rows × samples add up to more than 65536");
  std::string landmarks;
  for (int k = 0; k < 1100; ++k)
    landmarks += "landmark 2.1 curve 0 sample 0\n";
  const int had = static_cast<int>(neutral().landmarks.size());
  expect(landmarks, lines + 1024 - had + 1, "more than 1024 landmarks");
}

TEST_CASE("readCurveSet reads regular files only, and not past 16 MiB") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("toonface-curves-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("/dev/zero", dir / "zero.curves");  // must not grow memory without end
  REQUIRE(::mkfifo((dir / "fifo.curves").c_str(), 0600) == 0);
  std::ofstream(dir / "huge.curves");
  fs::resize_file(dir / "huge.curves", 1ull << 34);
  for (const char* name : {"zero.curves", "fifo.curves", "huge.curves"}) {
    auto r = expr::readCurveSet((dir / name).string());
    REQUIRE_FALSE(r.ok());
    INFO(r.error().text());
    CHECK(r.error().file == (dir / name).string());
  }
  fs::remove_all(dir);
}
