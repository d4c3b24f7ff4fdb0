// bench_mesh: loading a 500k-triangle OBJ hull, beside floors measured in the same run:
//   floor/read_bytes:  reading the file's bytes into memory (the least any loader costs);
//   floor/assimp_bare: assimp's ReadFile with aiProcess_Triangulate only (the parser alone);
//   assimp/smooth_join: assimp with the importer's post-processing (smooth normals, vertex joining, ...).
//   import/full:       assets::import_mesh (triangle pre-scan, assimp with smooth normals and vertex joining,
//                      the frame map and our position weld): what a scene load pays.
// Also: hydrostatics and topology checks of that mesh, and generating a 120-station hull.
// The ratios import/full : floors are printed at the end. (Issue reference: 0.74 s measured for 500k
// triangles with smooth normals and vertex joining.)
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "assets/hull_generator.hpp"
#include "assets/hydrostatics.hpp"
#include "assets/mesh_checks.hpp"
#include "assets/mesh_io.hpp"

namespace {

std::map<std::string, double>& results() {
  static std::map<std::string, double> r;
  return r;
}

void record(benchmark::State& state, const std::string& name, double total_s) {
  const double s = total_s / static_cast<double>(state.iterations());
  state.counters["s_per_iter"] = s;
  results()[name] = s;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The 500k-triangle hull (2050 stations x 60 levels), generated once and written as OBJ in the temp dir.
struct BigHull {
  assets::TriangleMesh mesh;
  std::filesystem::path obj;
  BigHull() {
    assets::HullMeshOptions options;
    options.stations = 2050;
    options.levels_below_waterline = 40;
    options.levels_above_waterline = 20;
    mesh = assets::generate_hull(assets::preset_particulars("tanker"), options).mesh_H;
    obj = std::filesystem::temp_directory_path() / "shipsim_bench_mesh_500k.obj";
    assets::export_mesh(mesh, obj, assets::MeshFormat::kObj, assets::AssetFrame::z_up());
    std::printf("bench_mesh: %zu triangles, %zu vertices, OBJ %.1f MB at %s\n", mesh.triangle_count(),
                mesh.vertex_count(), static_cast<double>(std::filesystem::file_size(obj)) / 1e6,
                obj.string().c_str());
  }
  ~BigHull() { std::filesystem::remove(obj); }
};

BigHull& big() {
  static BigHull hull;
  return hull;
}

void BM_FloorReadBytes(benchmark::State& state) {
  const auto& path = big().obj;
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    benchmark::DoNotOptimize(buffer.str().size());
    total += seconds_since(start);
  }
  record(state, "floor/read_bytes", total);
}

void BM_FloorAssimpBare(benchmark::State& state) {
  const auto& path = big().obj;
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate);
    benchmark::DoNotOptimize(scene);
    total += seconds_since(start);
  }
  record(state, "floor/assimp_bare", total);
}

void BM_AssimpSmoothJoin(benchmark::State& state) {
  const auto& path = big().obj;
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(
        path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                           aiProcess_ForceGenNormals | aiProcess_PreTransformVertices |
                           aiProcess_SortByPType | aiProcess_ValidateDataStructure);
    benchmark::DoNotOptimize(scene);
    total += seconds_since(start);
  }
  record(state, "assimp/smooth_join", total);
}

void BM_ImportFull(benchmark::State& state) {
  const auto& path = big().obj;
  assets::ImportOptions options;
  options.frame = assets::AssetFrame::z_up();
  double total = 0;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto imported = assets::import_mesh(path, options);
    triangles = imported.mesh_H.triangle_count();
    total += seconds_since(start);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  record(state, "import/full", total);
}

void BM_Hydrostatics500k(benchmark::State& state) {
  const auto& mesh = big().mesh;
  for (auto _ : state) benchmark::DoNotOptimize(assets::compute_hydrostatics(mesh).volume_m3);
}

void BM_Topology500k(benchmark::State& state) {
  const auto& mesh = big().mesh;
  for (auto _ : state) benchmark::DoNotOptimize(assets::check_topology(mesh).signed_volume_m3);
}

void BM_GenerateHull120(benchmark::State& state) {
  const auto p = assets::preset_particulars("tanker");
  for (auto _ : state) benchmark::DoNotOptimize(assets::generate_hull(p).mesh_H.triangle_count());
}

BENCHMARK(BM_FloorReadBytes)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FloorAssimpBare)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_AssimpSmoothJoin)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ImportFull)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_Hydrostatics500k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Topology500k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GenerateHull120)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  big();  // generate the file outside the timed loops
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const auto& r = results();
  if (r.count("import/full") && r.count("floor/read_bytes") && r.count("floor/assimp_bare") &&
      r.count("assimp/smooth_join")) {
    const double full = r.at("import/full");
    std::printf(
        "500k-triangle OBJ: import %.3f s = %.1f x reading its bytes (%.3f s), %.2f x assimp's bare parse "
        "(%.3f s), %.2f x assimp with the same post-processing (%.3f s)\n",
        full, full / r.at("floor/read_bytes"), r.at("floor/read_bytes"), full / r.at("floor/assimp_bare"),
        r.at("floor/assimp_bare"), full / r.at("assimp/smooth_join"), r.at("assimp/smooth_join"));
  }
  return 0;
}
