// Scene-stage timings, and the ray tracer's BVH build beside them for scale.  Run: build-bench/bench/scene/bench_scene --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true (medians in the report).  The benchmark scenes are read
// from ../shared/scenes (override with the SOFTGFX_SCENES environment variable).
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <softgfx/geometry/normals.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/shading/reflection.h>
#include <softgfx/trace/scene_accel.h>

namespace {

using namespace softgfx;

std::string scene_path(const char* name) {
  const char* dir = std::getenv("SOFTGFX_SCENES");
  return std::string(dir ? dir : SOFTGFX_SCENES_DIR) + "/" + name + ".json";
}

// load_scene: JSON, validation, the OBJ file (time_ms.load of `softgfx render`).
void BM_LoadScene(benchmark::State& state, const char* name) {
  const std::string path = scene_path(name);
  for (auto _ : state) benchmark::DoNotOptimize(load_scene(path));
}
BENCHMARK_CAPTURE(BM_LoadScene, bunny, "stanford-bunny")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadScene, ogre, "ogre")->Unit(benchmark::kMillisecond);

// tessellate: triangulation, area-weighted vertex normals, world transform, the closed test.
void BM_TessellateScene(benchmark::State& state, const char* name) {
  const Scene scene = load_scene(scene_path(name)).scene;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const auto meshes = tessellate(scene);
    triangles = triangle_count(meshes);
    benchmark::DoNotOptimize(meshes.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * triangles));
}
BENCHMARK_CAPTURE(BM_TessellateScene, bunny, "stanford-bunny")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TessellateScene, ogre, "ogre")->Unit(benchmark::kMillisecond);

// The closed test alone (half-edge topology of the welded mesh and the signed volume).
void BM_ClosedSurface(benchmark::State& state) {
  const Scene scene = load_scene(scene_path("stanford-bunny")).scene;
  const Mesh& mesh = *std::get<MeshShape>(scene.objects.at(0).shape).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(is_closed_surface(mesh));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * mesh.face_count()));
}
BENCHMARK(BM_ClosedSurface)->Unit(benchmark::kMillisecond);

// prepare_scene as the ray tracer calls it (analytic shapes kept; a mesh is tessellated):
// time_ms.build of `softgfx render --method raytrace` less the BVH and the tracer's own copy into
// its primitive arrays.  The steps beside it: the corner normals and the closed test.
void BM_PrepareScene(benchmark::State& state, const char* name) {
  const Scene scene = load_scene(scene_path(name)).scene;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const PreparedScene prepared = prepare_scene(scene, {}, AnalyticShapes::Keep);
    triangles = prepared.triangle_count();
    benchmark::DoNotOptimize(prepared.meshes.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * triangles));
}
BENCHMARK_CAPTURE(BM_PrepareScene, bunny, "stanford-bunny")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PrepareScene, ogre, "ogre")->Unit(benchmark::kMillisecond);

// The ray tracer's build split the way `softgfx render --method raytrace` times it, in one
// process: scene_geometry (prepare_scene's triangles copied into the tracer's primitive arrays)
// and SceneAccel (the BVH over them; bvh.build_ms).  Preparation's share is the ratio of the two.
void BM_TracerGeometry(benchmark::State& state) {
  const Scene scene = load_scene(scene_path("stanford-bunny")).scene;
  for (auto _ : state) benchmark::DoNotOptimize(trace::scene_geometry(scene).triangle_count());
}
BENCHMARK(BM_TracerGeometry)->Unit(benchmark::kMillisecond);

void BM_TracerBvh(benchmark::State& state) {
  const Scene scene = load_scene(scene_path("stanford-bunny")).scene;
  for (auto _ : state) {
    state.PauseTiming();
    trace::SceneGeometry geo = trace::scene_geometry(scene);
    state.ResumeTiming();
    trace::SceneAccel accel(std::move(geo));
    benchmark::DoNotOptimize(accel.stats().nodes);
  }
}
BENCHMARK(BM_TracerBvh)->Unit(benchmark::kMillisecond);

void BM_CornerNormals(benchmark::State& state, double crease_deg) {
  const Scene scene = load_scene(scene_path("stanford-bunny")).scene;
  const Mesh& mesh = *std::get<MeshShape>(scene.objects.at(0).shape).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(corner_normals(mesh, {NormalWeighting::Area, crease_deg}));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * mesh.face_count()));
}
// 180°: smooth everywhere, one sum per vertex; 60°: the per-corner loop with creases.
BENCHMARK_CAPTURE(BM_CornerNormals, smooth, 180.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CornerNormals, crease60, 60.0)->Unit(benchmark::kMillisecond);

void BM_TessellateBuiltin(benchmark::State& state, const char* name) {
  const Scene scene = builtin_scene(name);
  for (auto _ : state) benchmark::DoNotOptimize(tessellate(scene));
}
BENCHMARK_CAPTURE(BM_TessellateBuiltin, teapot, "teapot")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TessellateBuiltin, glass, "glass")->Unit(benchmark::kMillisecond);

// The reflection sum at 4096 shading points with a point, a spot and a directional light:
// the rasterizer's float path (model chosen once, outside the loop) against the double one.
struct ShadingInput {
  std::vector<Vec3> p, n, v;
  Scene scene;
  Material material;
};

ShadingInput shading_input(ReflectionModel model) {
  ShadingInput in;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 4096; ++i) {
    in.p.push_back({u(rng), u(rng), u(rng)});
    const Vec3 n = normalize(Vec3{u(rng), u(rng), 1.5});
    in.n.push_back(n);
    in.v.push_back(normalize(Vec3{u(rng), u(rng), 2.0}));
  }
  Light point;
  point.position = {1, 2, 3};
  point.attenuation = {1, 0.1, 0.01};
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {-2, 3, 2};
  spot.direction = {0.5, -1, -0.5};
  spot.exponent = 8;
  spot.cutoff_deg = 60;
  Light sun;
  sun.type = LightType::Directional;
  sun.direction = {-1, -1, -1};
  in.scene.lights = {point, spot, sun};
  in.scene.ambient = Color::gray(0.1);
  in.material.ks = 0.5;
  in.material.shininess = 40;
  in.material.model = model;
  return in;
}

// The same loop in precision T: parameters precomputed, the model chosen once outside the loop.
template <typename T>
void BM_ShadePrecomputed(benchmark::State& state) {
  const ShadingInput in = shading_input(static_cast<ReflectionModel>(state.range(0)));
  const SurfaceParams<T> s = surface_params<T>(in.material, in.scene.ambient);
  std::vector<LightParams<T>> lights;
  for (const Light& l : in.scene.lights) lights.push_back(light_params<T>(l));
  auto cast = [](Vec3 x) { return Vec3T<T>(T(x.x), T(x.y), T(x.z)); };
  std::vector<Vec3T<T>> p, n, v;
  for (std::size_t i = 0; i < in.p.size(); ++i) {
    p.push_back(cast(in.p[i]));
    n.push_back(cast(in.n[i]));
    v.push_back(cast(in.v[i]));
  }
  for (auto _ : state)
    with_reflection_model(s.model, [&](auto m) {
      Rgb<T> sum{};
      for (std::size_t i = 0; i < p.size(); ++i) sum += shade<m.value, T>(s, lights, p[i], n[i], v[i]);
      benchmark::DoNotOptimize(sum);
    });
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * p.size()));
}
BENCHMARK(BM_ShadePrecomputed<float>)->Arg(0)->Arg(1)->Arg(2)->ArgName("model");
BENCHMARK(BM_ShadePrecomputed<double>)->Arg(0)->Arg(1)->Arg(2)->ArgName("model");

// The double convenience entry (shade(scene, material, ...)): light parameters rebuilt per call.
void BM_ShadeSceneEntry(benchmark::State& state) {
  const ShadingInput in = shading_input(static_cast<ReflectionModel>(state.range(0)));
  for (auto _ : state) {
    Color sum{};
    for (std::size_t i = 0; i < in.p.size(); ++i)
      sum += shade(in.scene, in.material, in.material.color, in.p[i], in.n[i], in.v[i]);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * in.p.size()));
}
BENCHMARK(BM_ShadeSceneEntry)->Arg(0)->Arg(1)->Arg(2)->ArgName("model");

}  // namespace

BENCHMARK_MAIN();
