#include "render/renderer.h"

#include "gl/shader.h"
#include "render/mesh_features.h"
#include "render/preintegration.h"
#include "render/renderer_gpu.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace mfem::render {

namespace {

std::uint32_t checkedTetCount(const mesh::TetMesh& mesh) {
  if (mesh.tets.empty()) throw std::invalid_argument("Renderer: mesh has no tets");
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int c = 0; c < 4; ++c)
      if (mesh.tets[t][c] >= mesh.position.size())
        throw std::invalid_argument("Renderer: tet " + std::to_string(t) + " has vertex index " +
                                    std::to_string(mesh.tets[t][c]) + " out of range");
  return std::uint32_t(mesh.tets.size());
}

template <class T>
gl::Buffer upload(const std::vector<T>& data, const char* label) {
  gl::Buffer b(GLsizeiptr(data.size() * sizeof(T)), data.data(), 0);
  b.label(label);
  return b;
}

const std::vector<float>& psiTableOnce() {  // ~0.3 s of doubles; the same for every renderer and transfer
  static const std::vector<float> table = psiGammaTable(kPsiTableSize);
  return table;
}

ProgramWithCamera build(const std::vector<gl::ShaderStage>& stages, const std::vector<gl::Define>& defines = {}) {
  ProgramWithCamera p{gl::buildProgram(stages, defines)};
  p.locate();
  return p;
}

void buildPrograms(Renderer::Gpu& gpu);

}  // namespace

void ProgramWithCamera::locate() {
  view = program.uniform("view");
  projection = program.uniform("projection");
  scalarRange = program.uniform("scalarRange");
  scalarLayout = program.uniform("scalarLayout");
  opacityScale = program.uniform("opacityScale");
  colour = program.uniform("colour");
  pointSize = program.uniform("pointSize");
  tetCount = program.uniform("tetCount");
  autoRange = program.uniform("autoRange");
  count = program.uniform("count");
  perspective = program.uniform("perspective");
  rayFromPixel = program.uniform("rayFromPixel");
  lighting = program.uniform("lighting");
  flatSpan = program.uniform("flatSpan");
}

namespace {
void buildPrograms(Renderer::Gpu& gpu) {
  gpu.keys = build({{GL_COMPUTE_SHADER, "render/depth_keys.comp"}});
  gpu.range = build({{GL_COMPUTE_SHADER, "render/scalar_range.comp"}});
  const std::vector<gl::ShaderStage> hapt = {{GL_VERTEX_SHADER, "render/hapt.vert"},
                                             {GL_GEOMETRY_SHADER, "render/hapt.geom"},
                                             {GL_FRAGMENT_SHADER, "render/hapt.frag"}};
  gpu.volume = {build(hapt), build(hapt, {{"MFEM_HAPT_PERSPECTIVE"}})};
  gpu.litVolume = {build(hapt, {{"MFEM_HAPT_LIGHTING"}}), build(hapt, {{"MFEM_HAPT_PERSPECTIVE"}, {"MFEM_HAPT_LIGHTING"}})};
  gpu.fill = build(hapt, {{"MFEM_HAPT_FILL"}});
  for (ProgramWithCamera* p : {&gpu.volume[0], &gpu.volume[1], &gpu.litVolume[0], &gpu.litVolume[1]})
    glProgramUniform2f(p->program.id(), p->program.uniform("chordMapping"), float(kHaptChordScale),
                       float(1.0 / kHaptChordGMax));
  const gl::ShaderStage inspect{GL_VERTEX_SHADER, "render/inspect.vert"};
  gpu.surface = build({inspect, {GL_FRAGMENT_SHADER, "render/inspect.frag"}}, {{"MFEM_SHADE_SURFACE"}});
  gpu.overlay = build({inspect, {GL_FRAGMENT_SHADER, "render/inspect.frag"}}, {{"MFEM_SURFACE_OVERLAY"}});
  gpu.wireframe = build({inspect, {GL_FRAGMENT_SHADER, "render/inspect.frag"}}, {{"MFEM_FLAT_COLOUR"}});
  gpu.points = build({inspect, {GL_FRAGMENT_SHADER, "render/inspect.frag"}}, {{"MFEM_POINT_SPRITES"}});
}

void setupTables(Renderer::Gpu& gpu) {
  constexpr int n = TransferFunction::kSize;
  glTextureStorage1D(gpu.transfer.id(), 1, GL_RGBA32F, n);
  glTextureStorage3D(gpu.haptTable.id(), 1, GL_RGBA32F, n, n, kHaptTableSlices);
  for (const gl::Texture* t : {&gpu.transfer, &gpu.haptTable}) {
    glTextureParameteri(t->id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t->id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
      glTextureParameteri(t->id(), wrap, GL_CLAMP_TO_EDGE);
  }
  gpu.transfer.label("render.transfer");
  gpu.haptTable.label("render.haptTable");
}

}  // namespace

// Fills the transfer texture and the HAPT table from `transfer` when it differs from what they
// hold (a 4 KiB compare per frame; a new transfer function costs one table build and upload).
void uploadTransfer(Renderer::Gpu& gpu, const TransferFunction& transfer) {
  if (gpu.tableTransfer && *gpu.tableTransfer == transfer.table) return;
  constexpr int n = TransferFunction::kSize;
  glTextureSubImage1D(gpu.transfer.id(), 0, 0, n, GL_RGBA, GL_FLOAT, transfer.table.data());
  fillHaptTable(transfer, psiTableOnce(), kPsiTableSize, kHaptTableSlices, gpu.tableStaging);
  glTextureSubImage3D(gpu.haptTable.id(), 0, 0, 0, 0, n, n, kHaptTableSlices, GL_RGBA, GL_FLOAT, gpu.tableStaging.data());
  gpu.tableTransfer = transfer.table;
}

namespace {

// Returns the mesh's mean chord (from the same boundary faces).
double setupGeometry(Renderer::Gpu& gpu, const mesh::TetMesh& mesh) {
  const std::vector<glm::uvec3> faces = boundaryFaces(mesh);
  const std::vector<glm::uvec2> edges = uniqueEdges(mesh);
  gpu.faces = upload(faces, "render.boundaryFaces");
  gpu.edges = upload(edges, "render.edges");
  gpu.faceIndexCount = GLsizei(faces.size() * 3);
  gpu.edgeIndexCount = GLsizei(edges.size() * 2);
  gpu.facesVao = gl::VertexArray::create();
  gpu.edgesVao = gl::VertexArray::create();
  gpu.emptyVao = gl::VertexArray::create();
  glVertexArrayElementBuffer(gpu.facesVao.id(), gpu.faces.id());
  glVertexArrayElementBuffer(gpu.edgesVao.id(), gpu.edges.id());
  gpu.distanceScalar = upload(distanceToSurface(mesh, faces), "render.distanceScalar");
  gpu.distanceView = gl::Texture::bufferView(gpu.distanceScalar, GL_R32F);
  return meanChord(mesh, faces);
}

}  // namespace

Renderer::Renderer(const mesh::TetMesh& mesh)
    : vertexCount_(mesh.position.size()),
      tetCount_(checkedTetCount(mesh)),
      hasDatasetScalar_(mesh.scalar.size() == mesh.position.size() && !mesh.scalar.empty()),
      sorter_(std::uint32_t(tetCount_)),
      gpu_(std::make_unique<Gpu>()) {
  Gpu& gpu = *gpu_;
  gpu.tets = upload(mesh.tets, "render.tets");
  gpu.tetsView = gl::Texture::bufferView(gpu.tets, GL_RGBA32UI);
  std::vector<float> dataset(hasDatasetScalar_ ? mesh.scalar.begin() : mesh.scalar.end(), mesh.scalar.end());
  if (hasDatasetScalar_) {
    const auto [lo, hi] = std::minmax_element(dataset.begin(), dataset.end());
    datasetRange_ = {*lo, *hi};
  } else {
    dataset.assign(1, 0.0f);
  }
  gpu.datasetScalar = upload(dataset, "render.datasetScalar");
  gpu.datasetView = gl::Texture::bufferView(gpu.datasetScalar, GL_R32F);
  meanChord_ = setupGeometry(gpu, mesh);
  setupTables(gpu);
  buildPrograms(gpu);
  gpu.rangeBits.label("render.scalarRange");
  gpu.orderVao = gl::VertexArray::create();
  glVertexArrayVertexBuffer(gpu.orderVao.id(), 0, sorter_.order().id(), 0, sizeof(GLuint));
  glEnableVertexArrayAttrib(gpu.orderVao.id(), 0);
  glVertexArrayAttribIFormat(gpu.orderVao.id(), 0, 1, GL_UNSIGNED_INT, 0);
  glVertexArrayAttribBinding(gpu.orderVao.id(), 0, 0);
}

Renderer::~Renderer() = default;

void Renderer::draw(const Camera& camera, const gl::Buffer& positions, const RenderSettings& settings) {
  drawFrame(camera, positions, nullptr, settings);
}

void Renderer::draw(const Camera& camera, const gl::Buffer& positions, const gl::Buffer& simulationScalars,
                    const RenderSettings& settings) {
  const ScalarView packed{&simulationScalars, 1, 0};
  drawFrame(camera, positions, &packed, settings);
}

void Renderer::draw(const Camera& camera, const gl::Buffer& positions, const ScalarView& simulationScalars,
                    const RenderSettings& settings) {
  drawFrame(camera, positions, &simulationScalars, settings);
}

}  // namespace mfem::render
