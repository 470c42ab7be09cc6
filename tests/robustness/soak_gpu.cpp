#include "soak_gpu.h"

#include "sim/gpu/gpu_solver.h"

namespace mfem::test {
namespace {

class GpuSoakBody final : public SoakBody {
 public:
  GpuSoakBody(const mesh::TetMesh& mesh, const sim::Settings& settings) : solver_(mesh, settings) {}
  const sim::Settings& settings() const override { return solver_.settings(); }
  void setSettings(const sim::Settings& s) override { solver_.setSettings(s); }
  int substepsPerFrame() const override { return solver_.substepsPerFrame(); }
  double maxStretch() const override { return solver_.maxStretch(); }  // the watchdog's, a frame or two old
  double stiffening() const override { return solver_.stiffening(); }
  std::optional<std::size_t> invertedTets() const override { return solver_.invertedTets(); }  // the watchdog's last clean check
  sim::StabilityScale stabilityScale() const override { return solver_.stabilityScale(); }
  double restDiagonal() const override { return solver_.pointData().restDiagonal; }
  const std::vector<glm::dvec3>& restPosition() const override { return solver_.pointData().restPosition; }
  void setDrag(std::uint32_t point, const glm::dvec3& target, bool active) override { solver_.setDrag(point, target, active); }
  int step(int frameCap) override {
    const sim::SubstepPlan plan = solver_.substepPlan(frameCap);
    solver_.step(plan);
    return plan.count;  // the substep clock runs exactly the plan's count
  }
  void readState(std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& v) override {
    x = solver_.readPositions();
    v = solver_.readVelocities();
  }
  std::string watchdog() override {
    const std::size_t before = solver_.watchdogEvents();
    solver_.settleWatchdog();
    return solver_.watchdogEvents() > before ? solver_.watchdogCause() : std::string();
  }

 private:
  sim::gpu::GpuSolver solver_;
};

}  // namespace

std::unique_ptr<SoakBody> makeGpuSoakBody(const mesh::TetMesh& mesh, const sim::Settings& settings) {
  return std::make_unique<GpuSoakBody>(mesh, settings);
}

}  // namespace mfem::test
