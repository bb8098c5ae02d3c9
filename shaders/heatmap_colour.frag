#version 330 core
// The heatmap's values (S, D or xG: one R32F texel each, computed on the CPU by
// HeatmapValues) to colours at the same resolution (colormap.glsl), over the grass at the
// heatmap's opacity: one texel per fragment.
uniform sampler2D u_values;
uniform int u_log_scale;  // 1: log10 from u_log_min to 0; 0: linear from 0 to 1
uniform float u_log_min;
uniform float u_opacity;
uniform vec3 u_grass;  // mixed in here, once per texel, not once per screen pixel
out vec4 o_colour;

vec3 viridis(float t);  // colormap.glsl

void main() {
  float value = texelFetch(u_values, ivec2(gl_FragCoord.xy), 0).r;
  float t = u_log_scale != 0 ? (log(max(value, 1e-12)) / log(10.0) - u_log_min) / -u_log_min : value;
  o_colour = vec4(mix(u_grass, clamp(viridis(clamp(t, 0.0, 1.0)), 0.0, 1.0), u_opacity), 1.0);
}
