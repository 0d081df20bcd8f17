// phosphor_ray_bench: does Embree's packet or stream tracing pay on the rays
// a path tracer casts (issue 19)? It builds a scene's rays the way a
// wavefront tracer would hold them (one wavefront per bounce, in pixel order:
// camera rays, two bounces of cosine-sampled rays, and shadow rays toward the
// lamps) and traces every wavefront through the same Embree scene with
// rtcIntersect1 in a loop, rtcIntersect1M (stream), and rtcIntersect4/8/16
// (packets), on one thread, printing rays per second and the agreement of
// the hits with rtcIntersect1's.
//
// A benchmark, not part of the renderer: it includes Embree itself and
// queries the renderer's own Embree scene (EmbreeScene::handle), leaving out
// the renderer's shadow-ray filter, so that every method runs the same query.

#include <embree3/rtcore.h>
#include <fmt/core.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <type_traits>
#include <vector>

#include "builtin_catalog.h"
#include "core/render/embree_scene.h"
#include "core/render/frame.h"
#include "core/render/materials/local_directions.h"
#include "core/render/scene.h"
#include "core/render/shared/sampling.h"
#include "core/scene/scene_parser.h"

namespace phosphor {
namespace {

struct Ray {
  Vec3 origin, direction;
  float tMax;
};

// A small deterministic generator for the bench's own random numbers.
struct Rng {
  std::uint64_t state;
  float next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<float>(static_cast<std::uint32_t>(state >> 40)) * 0x1.0p-24f;
  }
};

RTCRayHit toRayHit(const Ray& r) {
  RTCRayHit rh;
  rh.ray.org_x = r.origin.x, rh.ray.org_y = r.origin.y, rh.ray.org_z = r.origin.z;
  rh.ray.dir_x = r.direction.x, rh.ray.dir_y = r.direction.y, rh.ray.dir_z = r.direction.z;
  rh.ray.tnear = 0.0f, rh.ray.tfar = r.tMax, rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu, rh.ray.id = 0, rh.ray.flags = 0;
  rh.hit.geomID = rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

// The wavefronts: camera rays, then for every hit a cosine-sampled bounce
// (twice), and from the first bounce's hits a shadow ray to a lamp point.
struct Wavefronts {
  std::vector<Ray> camera, bounce1, bounce2, shadow;
};

Wavefronts makeWavefronts(const Scene& scene, int width, int height, int spp) {
  Wavefronts w;
  Rng rng{0x853c49e6748fea9bull};
  const LightSet& lights = scene.lights();
  LanePowers powers = lights.makeScratch();
  // Lamps are chosen at the wavelength where they emit most in total, so a
  // line lamp (nothing at 555 nm) gets shadow rays too.
  double peak = 555.0, peakPower = 0.0;
  for (double lambda = 360.0; lambda <= 830.0; lambda += 0.25) {
    double power = 0.0;
    for (std::size_t l = 0; l < lights.size(); ++l) power += lights.power(l, lambda);
    if (power > peakPower) peak = lambda, peakPower = power;
  }
  WavelengthSample tuple;
  tuple.lambda.fill(peak);
  tuple.pdf.fill(1.0);
  lights.evaluate(tuple, powers);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int s = 0; s < spp; ++s) {
        float px = float(x) + rng.next(), py = float(y) + rng.next();
        CameraRay c = scene.camera().generateRay(px * float(scene.camera().width()) / float(width),
                                                 py * float(scene.camera().height()) / float(height),
                                                 Vec2(rng.next(), rng.next()));
        w.camera.push_back({c.origin, c.direction, std::numeric_limits<float>::infinity()});
      }
  auto bounce = [&](const std::vector<Ray>& from, std::vector<Ray>& to, std::vector<Ray>* shadows) {
    for (const Ray& r : from) {
      std::optional<SurfaceHit> hit = scene.intersect(r.origin, r.direction);
      if (!hit) continue;
      Frame frame = Frame::fromNormal(hit->geometricNormal);
      Vec3 local = toFloat(sampleCosineHemisphere(rng.next(), rng.next()));
      if (glm::dot(hit->geometricNormal, r.direction) > 0.0f) local.z = -local.z;  // the side the ray came from
      Vec3 d = glm::normalize(frame.toWorld(local));
      to.push_back({offsetRayOrigin(hit->point(), d), d, std::numeric_limits<float>::infinity()});
      if (!shadows) continue;
      Vec2 uPoint(rng.next(), rng.next());
      std::optional<LightSample> ls = lights.sample(hit->position, rng.next(), uPoint, powers);
      if (!ls) continue;
      Vec3 o = offsetRayOrigin(hit->point(), ls->target.position - hit->position);
      shadows->push_back({o, ls->target.position - o, 1.0f - 1e-4f});
    }
  };
  bounce(w.camera, w.bounce1, &w.shadow);
  bounce(w.bounce1, w.bounce2, nullptr);
  return w;
}

// What a closest-hit query found: the mesh and its triangle, or nothing.
std::uint64_t hitKey(unsigned geomID, unsigned primID) {
  return geomID == RTC_INVALID_GEOMETRY_ID ? ~std::uint64_t(0) : (std::uint64_t(geomID) << 32) | primID;
}

// The fraction of rays on which two methods' answers agree.
template <typename T>
double fractionSame(const std::vector<T>& a, const std::vector<T>& b) {
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i] == b[i];
  return a.empty() ? 1.0 : double(same) / double(a.size());
}

double seconds(const std::function<void()>& f, int repeat) {
  double best = 1e30;
  for (int r = 0; r < repeat; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// Packets of N rays in wavefront order; the last one partly valid.
template <int N, typename Packet, typename Fn>
void tracePackets(const std::vector<RTCRayHit>& in, std::vector<std::uint64_t>& hits, Fn trace) {
  alignas(64) Packet p;
  alignas(64) int valid[N];
  for (std::size_t base = 0; base < in.size(); base += N) {
    for (int k = 0; k < N; ++k) {
      valid[k] = base + k < in.size() ? -1 : 0;
      const RTCRayHit& r = in[std::min(base + k, in.size() - 1)];
      p.ray.org_x[k] = r.ray.org_x, p.ray.org_y[k] = r.ray.org_y, p.ray.org_z[k] = r.ray.org_z;
      p.ray.dir_x[k] = r.ray.dir_x, p.ray.dir_y[k] = r.ray.dir_y, p.ray.dir_z[k] = r.ray.dir_z;
      p.ray.tnear[k] = 0.0f, p.ray.tfar[k] = r.ray.tfar, p.ray.time[k] = 0.0f;
      p.ray.mask[k] = 0xFFFFFFFFu, p.ray.id[k] = 0, p.ray.flags[k] = 0;
      p.hit.geomID[k] = p.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
      p.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    trace(valid, p);
    for (int k = 0; k < N && base + k < in.size(); ++k)
      hits[base + k] = hitKey(p.hit.geomID[k], p.hit.primID[k]);
  }
}

struct Row {
  const char* method;
  double raysPerSecond;
  double agreement;  // the fraction of rays whose result is rtcIntersect1's
};

std::vector<Row> benchIntersect(RTCScene scene, const std::vector<Ray>& rays, int repeat) {
  std::vector<RTCRayHit> in(rays.size());
  std::transform(rays.begin(), rays.end(), in.begin(), toRayHit);
  std::vector<std::uint64_t> single(in.size()), other(in.size());
  RTCIntersectContext ctx;
  std::vector<Row> rows;
  auto agreement = [&] { return fractionSame(single, other); };
  auto rate = [&](double s) { return double(in.size()) / s; };
  double t = seconds(
      [&] {
        rtcInitIntersectContext(&ctx);
        for (std::size_t i = 0; i < in.size(); ++i) {
          RTCRayHit rh = in[i];
          rtcIntersect1(scene, &ctx, &rh);
          single[i] = hitKey(rh.hit.geomID, rh.hit.primID);
        }
      },
      repeat);
  rows.push_back({"rtcIntersect1", rate(t), 1.0});
  std::vector<RTCRayHit> stream(in.size());
  for (auto flag : {RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT, RTC_INTERSECT_CONTEXT_FLAG_COHERENT}) {
    t = seconds(
        [&] {
          stream = in;
          rtcInitIntersectContext(&ctx);
          ctx.flags = flag;
          rtcIntersect1M(scene, &ctx, stream.data(), unsigned(stream.size()), sizeof(RTCRayHit));
        },
        repeat);
    for (std::size_t i = 0; i < in.size(); ++i)
      other[i] = hitKey(stream[i].hit.geomID, stream[i].hit.primID);
    const bool coherent = flag == RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rows.push_back({coherent ? "rtcIntersect1M, coherent" : "rtcIntersect1M, incoherent", rate(t), agreement()});
  }
  auto packets = [&](auto width, auto kind, auto query, const char* name) {
    using Packet = decltype(kind);
    t = seconds(
        [&] {
          tracePackets<decltype(width)::value, Packet>(in, other, [&](int* valid, Packet& p) {
            rtcInitIntersectContext(&ctx);
            query(valid, scene, &ctx, &p);
          });
        },
        repeat);
    rows.push_back({name, rate(t), agreement()});
  };
  packets(std::integral_constant<int, 4>{}, RTCRayHit4{}, rtcIntersect4, "rtcIntersect4");
  packets(std::integral_constant<int, 8>{}, RTCRayHit8{}, rtcIntersect8, "rtcIntersect8");
  packets(std::integral_constant<int, 16>{}, RTCRayHit16{}, rtcIntersect16, "rtcIntersect16");
  return rows;
}

std::vector<Row> benchOccluded(RTCScene scene, const std::vector<Ray>& rays, int repeat) {
  std::vector<RTCRay> in(rays.size());
  std::transform(rays.begin(), rays.end(), in.begin(), [](const Ray& r) { return toRayHit(r).ray; });
  std::vector<char> single(in.size()), other(in.size());
  RTCIntersectContext ctx;
  std::vector<Row> rows;
  auto agreement = [&] { return fractionSame(single, other); };
  auto rate = [&](double s) { return double(in.size()) / s; };
  double t = seconds(
      [&] {
        rtcInitIntersectContext(&ctx);
        for (std::size_t i = 0; i < in.size(); ++i) {
          RTCRay r = in[i];
          rtcOccluded1(scene, &ctx, &r);
          single[i] = r.tfar < 0.0f;
        }
      },
      repeat);
  rows.push_back({"rtcOccluded1", rate(t), 1.0});
  std::vector<RTCRay> stream(in.size());
  t = seconds(
      [&] {
        stream = in;
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        rtcOccluded1M(scene, &ctx, stream.data(), unsigned(stream.size()), sizeof(RTCRay));
      },
      repeat);
  for (std::size_t i = 0; i < in.size(); ++i) other[i] = stream[i].tfar < 0.0f;
  rows.push_back({"rtcOccluded1M, incoherent", rate(t), agreement()});
  t = seconds(
      [&] {
        alignas(64) RTCRay16 p;
        alignas(64) int valid[16];
        rtcInitIntersectContext(&ctx);
        for (std::size_t base = 0; base < in.size(); base += 16) {
          for (int k = 0; k < 16; ++k) {
            valid[k] = base + k < in.size() ? -1 : 0;
            const RTCRay& r = in[std::min(base + k, in.size() - 1)];
            p.org_x[k] = r.org_x, p.org_y[k] = r.org_y, p.org_z[k] = r.org_z;
            p.dir_x[k] = r.dir_x, p.dir_y[k] = r.dir_y, p.dir_z[k] = r.dir_z;
            p.tnear[k] = 0.0f, p.tfar[k] = r.tfar, p.time[k] = 0.0f;
            p.mask[k] = 0xFFFFFFFFu, p.id[k] = 0, p.flags[k] = 0;
          }
          rtcOccluded16(valid, scene, &ctx, &p);
          for (int k = 0; k < 16 && base + k < in.size(); ++k) other[base + k] = p.tfar[k] < 0.0f;
        }
      },
      repeat);
  rows.push_back({"rtcOccluded16", rate(t), agreement()});
  return rows;
}

}  // namespace
}  // namespace phosphor

int main(int argc, char** argv) {
  using namespace phosphor;
  CLI::App app{"Embree single-ray, stream and packet queries on a scene's path-tracing wavefronts"};
  std::string file;
  int width = 128, height = 128, spp = 16, repeat = 5;
  app.add_option("scene", file, "scene file")->required()->check(CLI::ExistingFile);
  std::vector<int> resolution{width, height};
  app.add_option("--resolution", resolution, "W H (default 128 128)")->expected(2)->check(CLI::Range(1, 16384));
  app.add_option("--spp", spp, "camera rays per pixel (default 16)")->check(CLI::Range(1, 4096));
  app.add_option("--repeat", repeat, "timings per method; the fastest is reported (default 5)")
      ->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);
  width = resolution[0], height = resolution[1];
  try {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    const SpectrumCatalog& catalog = builtinCatalog();
    Scene scene(parseSceneFile(file, catalog), catalog);
    Wavefronts w = makeWavefronts(scene, width, height, spp);
    EmbreeScene embree(scene.meshes());  // the renderer's own build: flags, quality, geometry IDs
    auto rtc = static_cast<RTCScene>(embree.handle());
    fmt::print("{}: {} triangles, {}x{}, {} spp, one thread, Embree {}.{}.{}, best of {}\n\n", file,
               scene.triangleCount(), width, height, spp, RTC_VERSION_MAJOR, RTC_VERSION_MINOR, RTC_VERSION_PATCH,
               repeat);
    fmt::print("| wavefront | rays | method | Mrays/s | over one-ray | same result |\n");
    fmt::print("| --- | --- | --- | --- | --- | --- |\n");
    double worst = 1.0;
    auto print = [&](const char* name, std::size_t n, const std::vector<Row>& rows) {
      if (n == 0) return;  // e.g. no lamp a surface can sample
      for (const Row& r : rows) worst = std::min(worst, r.agreement);
      for (const Row& r : rows)
        fmt::print("| {} | {} | {} | {:.2f} | {:.2f} | {:.4f} |\n", name, n, r.method, r.raysPerSecond * 1e-6,
                   r.raysPerSecond / rows.front().raysPerSecond, r.agreement);
    };
    print("camera", w.camera.size(), benchIntersect(rtc, w.camera, repeat));
    print("bounce 1", w.bounce1.size(), benchIntersect(rtc, w.bounce1, repeat));
    print("bounce 2", w.bounce2.size(), benchIntersect(rtc, w.bounce2, repeat));
    print("shadow", w.shadow.size(), benchOccluded(rtc, w.shadow, repeat));
    // Every method runs the same query, so their answers must agree: a
    // speed-up with other hits would be a packet built wrong, not a gain.
    if (worst < 0.999) {
      fmt::print(stderr, "phosphor_ray_bench: error: a method's hits agree with rtcIntersect1's on only {:.4f} "
                 "of the rays\n", worst);
      return 2;
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "phosphor_ray_bench: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
