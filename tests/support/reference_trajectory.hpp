#pragma once
// A trajectory in which every value is a known function of (frame, cell, vertex or column),
// written by the C++ writer and read back by the C++ reader (test_trajectory_file.cpp) and
// by the Python reader users call (regression/check_python_reader.py, same formulas), so
// that every column of the format is checked on both sides. Cell 1 divides between frames 1
// and 2: frames 0 and 1 hold cells 0 and 1, frames 2 to 4 cells 0, 2 and 3 (daughters of 1).
// Cell 0 is remeshed between frames 2 and 3: from frame 3 on it has another control mesh
// (5 vertices, 6 triangles) in /cells/0/mesh_1.
#include <string>
#include <vector>

#include "io/trajectory_file.hpp"

namespace activesurf::reference_trajectory {

inline constexpr int kFrames = 5, kCells = 2, kScalars = 6, kStatistics = 8;
inline constexpr int kDivisionFrame = 2, kRemeshFrame = 3;
inline bool remeshed(int k, int c) { return c == 0 && k >= kRemeshFrame; }
inline int vertices(int k, int c) { return remeshed(k, c) ? 5 : 4; }
inline int surface_points(int k, int c) { return remeshed(k, c) ? 14 : 9; }
inline std::vector<int> triangles(int k, int c) {
  return remeshed(k, c) ? std::vector<int>{0, 1, 2, 0, 2, 3, 0, 3, 1, 4, 2, 1, 4, 3, 2, 4, 1, 3}
                        : std::vector<int>{0, 1, 2, 0, 2, 3};
}
inline std::vector<int> surface_triangles(int k, int c) {
  if (!remeshed(k, c)) return {0, 4, 5, 4, 1, 6, 5, 6, 2, 4, 6, 5, 0, 5, 7, 7, 8, 3};
  std::vector<int> out(72);
  for (int i = 0; i < 72; ++i) out[i] = (5 * i) % 14;
  return out;
}
inline const char* kConfiguration = "time: {end: 1.0}";

// Dyadic fractions only: every value is exact in binary, whatever the compiler contracts
// into fused multiply-adds, so both readers can compare with ==.
inline double time(int k) { return 0.5 * k; }
inline double position(int k, int c, int i) { return 0.5 * k + c + i / 1024.0; }  // i over 3 N entries
inline double velocity(int k, int c, int i) { return -0.5 * k - 0.25 * c - i / 512.0; }
// Column s of the scalars: pressure, volume, area, energy, adhesion energy, contact area,
// remeshed aspect ratio.
inline double scalar(int k, int c, int s) { return 1 + s + 0.125 * k + c / 64.0; }
inline double surface_position(int k, int c, int i) { return 0.25 * k - c + i / 256.0; }
inline double surface_velocity(int k, int c, int i) { return 2.0 * k + 0.5 * c - i / 128.0; }
inline double statistic(int k, int j) { return 10.0 * j + k + (j == 7 ? 0.25 : 0); }

inline std::vector<int> living(int k) { return k < kDivisionFrame ? std::vector<int>{0, 1} : std::vector<int>{0, 2, 3}; }
inline CellLineage lineage(int c) {
  return c < kCells ? CellLineage{-1, 0.0, 0, c, 1.0 + c / 8.0} : CellLineage{1, 0.75, 1, 1, 0.5 + c / 8.0};
}
inline TrajectoryWriter::CellTopology topology(int k, int c) {
  return {vertices(k, c), triangles(k, c), surface_points(k, c), surface_triangles(k, c), c, lineage(c)};
}

inline TrajectoryFrame frame(int k) {
  TrajectoryFrame f;
  f.time = time(k);
  for (int c : living(k)) {
    CellFrame cf;
    cf.id = c;
    for (int i = 0; i < 3 * vertices(k, c); ++i) {
      cf.positions.push_back(position(k, c, i));
      cf.velocities.push_back(velocity(k, c, i));
    }
    for (int i = 0; i < 3 * surface_points(k, c); ++i) {
      cf.surface_positions.push_back(surface_position(k, c, i));
      cf.surface_velocities.push_back(surface_velocity(k, c, i));
    }
    cf.pressure = scalar(k, c, 0), cf.volume = scalar(k, c, 1), cf.area = scalar(k, c, 2);
    cf.energy = scalar(k, c, 3), cf.adhesion_energy = scalar(k, c, 4), cf.contact_area = scalar(k, c, 5);
    cf.remeshed_aspect = scalar(k, c, 6);
    f.cells.push_back(cf);
  }
  return f;
}

inline std::vector<double> statistics(int k) {
  std::vector<double> s;
  for (int j = 0; j < kStatistics; ++j) s.push_back(statistic(k, j));
  return s;
}

inline void write(const std::string& path) {
  TrajectoryWriter w(path, {topology(0, 0), topology(0, 1)}, {{"configuration", kConfiguration}, {"code", "reference"}});
  for (int k = 0; k < kFrames; ++k) {
    std::vector<TrajectoryWriter::CellTopology> cells;
    for (int c : living(k)) cells.push_back(topology(k, c));
    w.prepare(cells);
    w.append(frame(k), statistics(k));
  }
}

}  // namespace activesurf::reference_trajectory
