// The rendered mesh follows the simulation points (src/app/mapped_simulation.h, src/mesh/vertex_map.h):
// one invocation per render vertex v, x_v = sum_a w_a x_{p_a}, and the shown scalar the same way.
// A render vertex at a simulation point has w = (1, 0, 0, 0) and copies it bit for bit.
layout(local_size_x = 256) in;

layout(std430, binding = 0) readonly buffer SimulationPositions { vec4 simulationPosition[]; };  // (x, 1) per point
layout(std430, binding = 1) readonly buffer MapPoints { uvec4 mapPoint[]; };     // per render vertex
layout(std430, binding = 2) readonly buffer MapWeights { vec4 mapWeight[]; };    // per render vertex, sum 1
layout(std430, binding = 3) writeonly buffer RenderPositions { vec4 renderPosition[]; };
layout(std430, binding = 4) readonly buffer SimulationScalars { float simulationScalar[]; };  // a StridedFloats view
layout(std430, binding = 5) writeonly buffer RenderScalars { float renderScalar[]; };

uniform uint count;         // render vertices
uniform int scalarStride;   // the view's stride and offset, floats
uniform int scalarOffset;
uniform bool withScalars;   // false: positions only (the frame does not draw the scalar)

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= count) return;
  uvec4 p = mapPoint[v];
  vec4 w = mapWeight[v];
  if (w.yzw == vec3(0.0)) {  // a coinciding vertex: an exact copy
    renderPosition[v] = vec4(simulationPosition[p.x].xyz, 1.0);
    if (withScalars) renderScalar[v] = simulationScalar[int(p.x) * scalarStride + scalarOffset];
    return;
  }
  vec3 x = vec3(0.0);
  float s = 0.0;
  for (int a = 0; a < 4; ++a) {
    x += w[a] * simulationPosition[p[a]].xyz;
    if (withScalars) s += w[a] * simulationScalar[int(p[a]) * scalarStride + scalarOffset];
  }
  renderPosition[v] = vec4(x, 1.0);
  if (withScalars) renderScalar[v] = s;
}
