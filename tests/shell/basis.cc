// The in-house B-spline/NURBS basis of the shell module, against exact
// properties (no reference data needed):
//  - partition of unity of B-splines of degree 2, 3, 4 on open knot vectors
//    with repeated interior knots (|sum N - 1| <= 1e-14, sum of the first and
//    second derivatives <= 1e-10 relative), also of rational bases;
//  - first and second derivatives against central finite differences
//    (relative 1e-6 for B-splines and NURBS);
//  - refinement (degree elevation + knot insertion) leaves the geometry
//    unchanged: 400 points of a refined hemisphere patch agree with the
//    coarse patch to 1e-12 and lie on the sphere to 1e-12 (exact NURBS);
//  - the patch text format and tIGAr smesh files round-trip;
//  - bad knot vectors are rejected with a message.

#include <valvefsi/shell/knot_vector.h>
#include <valvefsi/shell/nurbs_patch.h>
#include <valvefsi/shell/patch_generators.h>
#include <valvefsi/shell/patch_io.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

using namespace valvefsi::shell;

static bool ok = true;

static void
expect(const bool condition, const std::string &what)
{
  if (!condition)
    {
      std::cout << "FAIL " << what << std::endl;
      ok = false;
    }
}

// value and derivatives of the sum of a function by index over all
// non-zero functions, at x
static double
basis_value(const KnotVector  &kv,
            const unsigned int i,
            const double       x,
            const unsigned int k)
{
  const unsigned int               s = kv.find_span(x);
  std::vector<std::vector<double>> d;
  kv.evaluate(s, x, 2, d);
  const unsigned int p = kv.degree();
  if (i + p < s || i > s)
    return 0;
  return d[k][i + p - s];
}

int
main()
{
  std::mt19937                           gen(42);
  std::uniform_real_distribution<double> uni(0.0, 1.0);

  // 1. univariate B-splines
  for (const unsigned int p : {2u, 3u, 4u})
    {
      std::vector<double> t(p + 1, 0.0);
      for (const double k : {0.1, 0.25, 0.25, 0.5, 0.7, 0.85})
        t.push_back(k);
      t.insert(t.end(), p + 1, 1.0);
      const KnotVector kv(p, t);
      double max_pu = 0, max_d1 = 0, max_d2 = 0, max_fd1 = 0, max_fd2 = 0;
      for (unsigned int n = 0; n < 200; ++n)
        {
          const double                     x = uni(gen);
          const unsigned int               s = kv.find_span(x);
          std::vector<std::vector<double>> d;
          kv.evaluate(s, x, 2, d);
          double s0 = 0, s1 = 0, s2 = 0;
          for (unsigned int j = 0; j <= p; ++j)
            {
              s0 += d[0][j];
              s1 += d[1][j];
              s2 += d[2][j];
            }
          max_pu        = std::max(max_pu, std::abs(s0 - 1));
          double scale1 = 0, scale2 = 0;
          for (unsigned int j = 0; j <= p; ++j)
            {
              scale1 = std::max(scale1, std::abs(d[1][j]));
              scale2 = std::max(scale2, std::abs(d[2][j]));
            }
          max_d1 = std::max(max_d1, std::abs(s1) / scale1);
          max_d2 = std::max(max_d2, std::abs(s2) / scale2);
          // finite differences away from knots (the derivatives jump there)
          const double h = 1e-6;
          if (kv.find_span(x - 2 * h) != s || kv.find_span(x + 2 * h) != s)
            continue;
          for (unsigned int j = 0; j <= p; ++j)
            {
              const unsigned int i = s - p + j;
              const double       fd1 =
                (basis_value(kv, i, x + h, 0) - basis_value(kv, i, x - h, 0)) /
                (2 * h);
              const double fd2 =
                (basis_value(kv, i, x + h, 1) - basis_value(kv, i, x - h, 1)) /
                (2 * h);
              max_fd1 = std::max(max_fd1, std::abs(fd1 - d[1][j]) / scale1);
              max_fd2 = std::max(max_fd2, std::abs(fd2 - d[2][j]) / scale2);
            }
        }
      std::cout << "degree " << p << ": |sum N - 1| " << max_pu << ", |sum N'| "
                << max_d1 << ", |sum N''| " << max_d2 << ", FD N' " << max_fd1
                << ", FD N'' " << max_fd2 << std::endl;
      expect(max_pu <= 1e-14,
             "partition of unity, degree " + std::to_string(p));
      expect(max_d1 <= 1e-10 && max_d2 <= 1e-10,
             "derivatives of the partition of unity, degree " +
               std::to_string(p));
      expect(max_fd1 <= 1e-6 && max_fd2 <= 1e-6,
             "finite-difference derivatives, degree " + std::to_string(p));
    }

  // 2. NURBS: rational basis of the hemisphere, refined
  NurbsPatch coarse = generators::hemisphere(10, 18, 90);
  NurbsPatch fine   = coarse;
  fine.refine({{1, 2}}, {{3, 4}});
  expect(fine.knots(0).degree() == 3 && fine.knots(1).degree() == 4,
         "degrees after elevation");
  // degree + 1 + interior knots (3 - 1 and 4 - 1 of them)
  expect(fine.n_control_points(0) == 3 + 1 + 2 &&
           fine.n_control_points(1) == 4 + 1 + 3,
         "control-point counts after refinement");
  double max_geo = 0, max_sphere = 0, max_pu = 0, max_fd = 0;
  for (unsigned int n = 0; n < 400; ++n)
    {
      const double u = uni(gen), v = uni(gen);
      const auto   xc = coarse.point(u, v), xf = fine.point(u, v);
      max_geo    = std::max(max_geo, xc.distance(xf));
      max_sphere = std::max(max_sphere, std::abs(xf.norm() - 10));
      ShapeValues sv;
      fine.shape_values(u, v, sv);
      double s = 0;
      for (const auto &d : sv.d)
        s += d[0];
      max_pu = std::max(max_pu, std::abs(s - 1));
      // derivatives of x(u, v) against finite differences of x
      const double         h = 1e-5;
      dealii::Tensor<1, 3> xu, xv, xuu, xvv, xuv;
      for (unsigned int a = 0; a < sv.indices.size(); ++a)
        {
          const auto &P = fine.control_points()[sv.indices[a]];
          xu += sv.d[a][1] * P;
          xv += sv.d[a][2] * P;
          xuu += sv.d[a][3] * P;
          xvv += sv.d[a][4] * P;
          xuv += sv.d[a][5] * P;
        }
      if (u < 2 * h || u > 1 - 2 * h || v < 2 * h || v > 1 - 2 * h)
        continue;
      const auto fdu = (fine.point(u + h, v) - fine.point(u - h, v)) / (2 * h);
      const auto fdv = (fine.point(u, v + h) - fine.point(u, v - h)) / (2 * h);
      // second differences of the first derivatives' scale: a larger step
      const double H = 1e-4;
      if (fine.knots(0).find_span(u - 2 * H) !=
            fine.knots(0).find_span(u + 2 * H) ||
          fine.knots(1).find_span(v - 2 * H) !=
            fine.knots(1).find_span(v + 2 * H))
        continue;
      const auto fduu =
        (fine.point(u + H, v) - 2 * fine.point(u, v) + fine.point(u - H, v)) /
        (H * H);
      const auto fdvv =
        (fine.point(u, v + H) - 2 * fine.point(u, v) + fine.point(u, v - H)) /
        (H * H);
      const auto fduv = (fine.point(u + H, v + H) - fine.point(u + H, v - H) -
                         fine.point(u - H, v + H) + fine.point(u - H, v - H)) /
                        (4 * H * H);
      max_fd = std::max({max_fd,
                         (fdu - xu).norm() / xu.norm(),
                         (fdv - xv).norm() / xv.norm(),
                         (fduu - xuu).norm() / xuu.norm(),
                         (fdvv - xvv).norm() / xvv.norm(),
                         (fduv - xuv).norm() / std::max(1.0, xuv.norm())});
    }
  std::cout << "refined hemisphere: |x_fine - x_coarse| " << max_geo
            << ", ||x| - R| " << max_sphere << ", |sum R - 1| " << max_pu
            << ", FD of x_u .. x_uv " << max_fd << std::endl;
  expect(max_geo <= 1e-12, "refinement leaves the geometry unchanged");
  expect(max_sphere <= 1e-12, "the NURBS hemisphere is exact");
  expect(max_pu <= 1e-14, "rational partition of unity");
  expect(max_fd <= 1e-5, "rational derivatives against finite differences");

  // the other generators are exact too: annulus radii and cylinder radius
  {
    NurbsPatch ann = generators::annulus(0.5, 2.0, 10, 130);
    ann.refine({{1, 1}}, {{4, 3}});
    NurbsPatch cyl = generators::cylinder_sector(3.0, 2.0, -50, 70);
    cyl.refine({{1, 1}}, {{3, 2}});
    double max_ann = 0, max_cyl = 0;
    for (unsigned int n = 0; n < 200; ++n)
      {
        const double u = uni(gen), v = uni(gen);
        const auto   x = ann.point(u, v);
        // v runs linearly in r from 0.5 to 2 (radial control points)
        max_ann =
          std::max(max_ann, std::abs(std::hypot(x[0], x[1]) - (0.5 + 1.5 * v)));
        const auto y = cyl.point(u, v);
        max_cyl = std::max(max_cyl, std::abs(std::hypot(y[0], y[2]) - 3.0));
      }
    std::cout << "annulus radius error " << max_ann << ", cylinder " << max_cyl
              << std::endl;
    expect(max_ann <= 1e-12, "the annulus generator is exact");
    expect(max_cyl <= 1e-12, "the cylinder sector generator is exact");
  }

  // 3. patch file round trip and a tIGAr smesh file
  {
    std::ostringstream out;
    write_patches(out, {fine, coarse});
    std::ofstream("basis-roundtrip.patch") << out.str();
    const auto back = read_patch_file("basis-roundtrip.patch");
    expect(back.size() == 2, "two patches read back");
    double diff = 0;
    for (unsigned int n = 0; n < 50; ++n)
      {
        const double u = uni(gen), v = uni(gen);
        diff = std::max(diff, back[0].point(u, v).distance(fine.point(u, v)));
      }
    expect(diff <= 1e-13, "patch file round trip");
    std::ofstream smesh("basis-smesh.1.txt");
    smesh << "3\n"
          << coarse.knots(0).degree() << " " << coarse.knots(1).degree()
          << "\n3 3\n0 0 0 1 1 1\n0 0 0 1 1 1\n";
    smesh.precision(17);
    for (unsigned int k = 0; k < coarse.n_control_points(); ++k)
      smesh << coarse.control_points()[k] << " " << coarse.weights()[k] << "\n";
    smesh.close();
    const auto s = read_smesh_file("basis-smesh.1.txt");
    double     d = 0;
    for (unsigned int n = 0; n < 50; ++n)
      {
        const double u = uni(gen), v = uni(gen);
        d = std::max(d, s.point(u, v).distance(coarse.point(u, v)));
      }
    expect(d <= 1e-13, "smesh file read");
    std::cout << "round trip " << diff << ", smesh " << d << std::endl;
  }

  // 4. bad input
  for (const auto &bad :
       std::vector<std::pair<unsigned int, std::vector<double>>>{
         {2, {0, 0, 1, 1}},                      // too short / not open
         {2, {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}}, // interior multiplicity 3
         {2, {0, 0, 0, 0.7, 0.3, 1, 1, 1}},      // decreasing
         {2, {0, 0, 0, 1, 1, 1, 1}}}) // end knot repeated p + 2 times
    {
      bool thrown = false;
      try
        {
          KnotVector(bad.first, bad.second);
        }
      catch (const std::invalid_argument &e)
        {
          thrown = true;
          std::cout << "rejected: " << e.what() << std::endl;
        }
      expect(thrown, "a bad knot vector is rejected");
    }

  std::cout << (ok ? "PASSED" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
