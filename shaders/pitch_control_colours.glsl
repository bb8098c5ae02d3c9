// Pitch control's diverging colour map: appended to pitch_control.frag's source (no #version).
// ColorBrewer's RdBu in five stops, P = 0 blue (defending), 0.5 white, 1 red (attacking); the
// legend uses the same stops (render::diverging_colour).
vec3 diverging(float p) {
  const vec3 stops[5] = vec3[5](vec3(0.020, 0.188, 0.380), vec3(0.263, 0.576, 0.765), vec3(0.969, 0.969, 0.969),
                                vec3(0.839, 0.376, 0.302), vec3(0.404, 0.000, 0.122));
  float t = clamp(p, 0.0, 1.0) * 4.0;
  int k = min(3, int(t));
  return mix(stops[k], stops[k + 1], t - float(k));
}
