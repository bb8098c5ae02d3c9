#version 330 core
// fullscreen.vert's one triangle over the viewport, with texture coordinates interpolated from
// those of the viewport's corners: no per-fragment arithmetic to find them.
uniform vec2 u_uv_min;  // at the viewport's bottom-left corner
uniform vec2 u_uv_max;  // at its top-right corner
out vec2 v_uv;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  v_uv = u_uv_min + p * (u_uv_max - u_uv_min);  // p runs to 2: the triangle reaches past the corner
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
