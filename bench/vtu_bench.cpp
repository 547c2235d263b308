// Write time and file size of a mode-shape .vtu in the three formats (ascii, binary, zlib)
// for a platform-like deck: an n x n grid of quads (default 256 x 256, 66049 nodes) with
// `modes` mode shapes (a displacement and a rotation 3-vector array each, smooth fields as
// plate modes are). Usage: vtu_bench [n] [modes] [folder]; the files stay in the folder
// (default /tmp) for reading back, e.g. with meshio.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include "bench_util.h"
#include "mesh/vtu_writer.h"

using namespace tmdfe;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 256;
  const int modes = argc > 2 ? std::atoi(argv[2]) : 20;
  const std::filesystem::path dir = argc > 3 ? argv[3] : "/tmp";
  mesh::VtuData v;
  const int np = n + 1;
  for (int j = 0; j < np; ++j) {
    for (int i = 0; i < np; ++i) v.points.emplace_back(3.0 * i / n, 2.0 * j / n, 0.0);
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Index a = j * np + i;
      v.cells.push_back({mesh::VtkCell::quad, {a, a + 1, a + 1 + np, a + np}});
    }
  }
  const double pi = std::numbers::pi;
  for (int m = 0; m < modes; ++m) {
    const int kx = 1 + m % 5, ky = 1 + m / 5;
    mesh::VtuArray u{"mode " + std::to_string(m + 1) + " displacement", 3, {}};
    mesh::VtuArray r{"mode " + std::to_string(m + 1) + " rotation", 3, {}};
    for (const Vec3& p : v.points) {
      const double sx = std::sin(kx * pi * p.x() / 6), sy = std::sin(ky * pi * p.y() / 2);
      const double w = sx * sy, rx = sx * std::cos(ky * pi * p.y() / 2) * ky * pi / 2;
      const double ry = -std::cos(kx * pi * p.x() / 6) * sy * kx * pi / 6;
      u.values.insert(u.values.end(), {1e-3 * w * p.y(), -1e-3 * w * p.x(), w});
      r.values.insert(r.values.end(), {rx, ry, 1e-3 * w});
    }
    v.point_data.push_back(std::move(u));
    v.point_data.push_back(std::move(r));
  }
  std::printf("vtu_bench: %d x %d quads, %zu nodes, %d modes (%d arrays)\n", n, n,
              v.points.size(), modes, 2 * modes);
  std::printf("%-8s %10s %12s %12s\n", "format", "write_s", "size_MB", "MB/s");
  for (mesh::VtuFormat f : {mesh::VtuFormat::ascii, mesh::VtuFormat::binary,
                            mesh::VtuFormat::zlib}) {
    const auto path = dir / (std::string("vtu_bench_") + mesh::to_string(f) + ".vtu");
    const double t0 = bench::now();
    mesh::write_vtu(path, v, {f, 1});
    const double s = bench::now() - t0;
    const double mb = std::filesystem::file_size(path) / 1e6;
    std::printf("%-8s %10.3f %12.2f %12.1f\n", mesh::to_string(f), s, mb, mb / s);
  }
  std::printf("peak RSS %.0f MiB\n", bench::peak_rss_mib());
}
