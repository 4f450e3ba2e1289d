// The renderer's GLSL sources (OpenGL 3.3 core), as raw strings.
#include "shaders.hpp"

namespace palpebra::render::shaders {

const char* const mesh_vertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_view_proj;
uniform mat4 u_model;  // identity for the head mesh; a synthetic cornea's pose per eye
out vec3 v_position;
out vec3 v_normal;
out vec2 v_uv;
#if VERTEX_LIT
out vec3 v_lit;        // the skin's shaded, display-encoded colour (fast quality)
#endif
void main() {
  vec4 p = u_model * vec4(a_position, 1.0);
  v_position = p.xyz;
  v_normal = mat3(u_model) * a_normal;
  v_uv = a_uv;
#if VERTEX_LIT
  v_lit = skin_colour(p.xyz, normalize(v_normal));
#endif
  gl_Position = u_view_proj * p;
}
)";

const char* const mesh_common = R"(
// Compiled once per part kind (KIND) and quality (HIGH 1: every term; 0: the
// viewer's cheap terms). Costs are per fragment on llvmpipe, which shades 8
// fragments at once: per-eye uniforms are chosen with selects, not indexed
// by a per-fragment eye (a gather), and pow/acos are kept out of hot paths.

uniform vec3 u_camera;
uniform vec3 u_light_dir[3];     // towards the light, unit
uniform vec3 u_light_col[3];
uniform vec3 u_skin_colour;      // linear
uniform vec3 u_iris_colour;      // linear
uniform float u_lid_shadow;

// Per eye (0 = left / +X, 1 = right).
uniform vec3 u_eye_centre[2];
uniform float u_eye_radius[2];
uniform vec3 u_eye_axis[2];      // current line of sight
uniform vec3 u_eye_up[2];        // the eye's up, rotated with it
uniform float u_limbus_radius[2];
uniform float u_iris_radius[2];
uniform float u_pupil_radius[2];
uniform int u_margin_count;      // 0 when the rig has no margins
uniform vec3 u_catch_centre[2];
uniform vec2 u_cornea[2];        // per eye: the corneal sphere's centre along the axis from the eye's centre, its radius (mm)  // the corneal centre of curvature at rest (the catch light's sphere)
uniform int u_interior;          // 1 while the dark globe interiors are drawn (black, label pupil)
// Each eye's margins as cubics y(t), t = (x - span.x) / span.y (lid_margins.hpp).
uniform vec4 u_upper_fit[2];
uniform vec4 u_lower_fit[2];
uniform vec4 u_upper_span;       // eye 0: xy, eye 1: zw
uniform vec4 u_lower_span;

const float PI = 3.14159265358979;

float hash(vec2 p) {
  p = fract(p * vec2(123.34, 456.21));
  p += dot(p, p + 45.32);
  return fract(p.x * p.y);
}
// Value noise, periodic in x with integer period `px`.
float vnoise(vec2 p, float px) {
  vec2 i = floor(p);
  vec2 f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  float x0 = mod(i.x, px), x1 = mod(i.x + 1.0, px);
  float a = hash(vec2(x0, i.y)), b = hash(vec2(x1, i.y));
  float c = hash(vec2(x0, i.y + 1.0)), d = hash(vec2(x1, i.y + 1.0));
  return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

// x^(1/2.2) to within 0.003 on [0, 1] with two square roots (a fitted
// 0.996 sqrt(x) + 0.0763 x^(1/4) - 0.0753 x): pow() per channel was a
// quarter of a close-up's shading time on llvmpipe.
vec3 encode_gamma(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 s1 = sqrt(c);
  return clamp(0.99617 * s1 + 0.07629 * sqrt(s1) - 0.07527 * c, 0.0, 1.0);
}

// x^n for n = 2^k by squaring.
float pow32(float x) { x *= x; x *= x; x *= x; x *= x; return x * x; }

float cubic(vec4 c, float t) { return c.x + t * (c.y + t * (c.z + t * c.w)); }

// Soft shadow and occlusion the lids cast on the globe: darkest just under the
// upper margin (lid and lashes above), a little above the lower margin.
float lid_occlusion(vec3 p, int e) {
  if (u_margin_count < 2) {
    // No margins in the rig: the upper lid always covers the globe's top, so
    // shade the upper part of the globe (head up, not the eye's up) softly.
    vec3 c0 = e == 0 ? u_eye_centre[0] : u_eye_centre[1];
    float h = normalize(p - c0).y;
    return 1.0 - 0.45 * u_lid_shadow * smoothstep(0.05, 0.45, h);
  }
  vec2 us = e == 0 ? u_upper_span.xy : u_upper_span.zw;
  vec2 ls = e == 0 ? u_lower_span.xy : u_lower_span.zw;
  float tu = (p.x - us.x) / us.y, tl = (p.x - ls.x) / ls.y;
  float s = 1.0;
  if (abs(tu) <= 1.0) {
    float d = max(cubic(e == 0 ? u_upper_fit[0] : u_upper_fit[1], tu) - p.y, 0.0);
    s *= 1.0 - 0.7 * u_lid_shadow * exp2(-d * 0.8015);   // exp(-d / 1.8 mm)
  } else {
    s *= 1.0 - 0.5 * u_lid_shadow;
  }
  if (abs(tl) <= 1.0) {
    float d = max(p.y - cubic(e == 0 ? u_lower_fit[0] : u_lower_fit[1], tl), 0.0);
    s *= 1.0 - 0.28 * u_lid_shadow * exp2(-d * 1.603);   // exp(-d / 0.9 mm)
  }
  return s;
}

// How much of the tear meniscus is at p of eye e: 1 on the lower margin,
// falling off over about 0.25 mm above it; 0 without margins.
float tear_meniscus(vec3 p, int e) {
  if (u_margin_count < 2) return 0.0;
  vec2 ls = e == 0 ? u_lower_span.xy : u_lower_span.zw;
  float tl = (p.x - ls.x) / ls.y;
  if (abs(tl) > 0.92) return 0.0;  // thins out toward the corners
  float d = p.y - cubic(e == 0 ? u_lower_fit[0] : u_lower_fit[1], tl);
  return d < -0.1 ? 0.0 : exp2(-max(d, 0.0) * 5.77);  // exp(-d / 0.25 mm)
}

vec3 hemisphere_ambient(vec3 n) {
  return mix(vec3(0.05, 0.045, 0.045), vec3(0.16, 0.17, 0.19), 0.5 + 0.5 * n.y);
}

vec3 skin_shading(vec3 n, vec3 v, vec3 albedo, float wet, float spec_strength) {
  // Wrapped diffuse per channel: red light scatters furthest under skin, so
  // its terminator wraps furthest (a cheap stand-in for subsurface scattering).
  const vec3 wrap = vec3(0.55, 0.30, 0.25);
  const vec3 inv = 1.0 / (1.0 + wrap);
  vec3 c = hemisphere_ambient(n) * albedo * 1.4;
#if HIGH
  for (int i = 0; i < 3; ++i) {
#else
  // fast: the key light wrapped, the fill and rim as plain Lambert terms
  for (int i = 0; i < 1; ++i) {
#endif
    float ndl = dot(n, u_light_dir[i]);
    vec3 diff = clamp((vec3(ndl) + wrap) * inv, 0.0, 1.0);
    diff *= diff * 0.35 + 0.65;          // soften the wrapped terminator
    c += u_light_col[i] * albedo * diff;
  }
#if !HIGH
  c += (u_light_col[1] * max(dot(n, u_light_dir[1]), 0.0) + u_light_col[2] * max(dot(n, u_light_dir[2]), 0.0)) * albedo;
#endif
  // Specular from the key light only: a broad, subtle sheen and, where the
  // skin is wet, a sharp glint.
  vec3 l = u_light_dir[0];
  vec3 h = normalize(l + v);
  float ndh = max(dot(n, h), 0.0);
  float ndl = max(dot(n, l), 0.0);
  float f = 1.0 - max(dot(v, h), 0.0);
  float f2 = f * f;
  float fres = 0.04 + 0.96 * f2 * f2 * f;
  float s32 = pow32(ndh);
  float spec = spec_strength * fres * s32 * ndl * 3.0;
  float s128 = s32 * s32; s128 *= s128;
  float wet_spec = wet * 2.2 * s128 * step(0.0, ndl);
  return c + u_light_col[0] * vec3(spec + wet_spec);
}

// Sclera at p of eye e (rel = p - centre, split along / across the line of
// sight; cos_theta the cosine of the angle from it).
vec3 sclera_shading(vec3 p, vec3 n, vec3 v, int e, vec3 axis, vec3 up, vec3 perp, float along, float cos_theta,
                    float rho, float limbus) {
  // Off-white, pinker toward the corners (60 to 30 degrees of cosine), darker
  // in a soft ring at the limbus.
  vec3 albedo = vec3(0.80, 0.74, 0.69);
  albedo = mix(albedo, vec3(0.78, 0.52, 0.48), 0.45 * (1.0 - smoothstep(0.32, 0.85, cos_theta)));
#if HIGH
  // fine vessels: thin noisy streaks toward the corners
  vec3 right = cross(up, axis);
  float phi = atan(dot(perp, right), dot(perp, up));
  float theta = acos(clamp(cos_theta, -1.0, 1.0));
  float veins = vnoise(vec2((phi / (2.0 * PI) + 0.5) * 90.0, theta * 6.0), 90.0);
  veins = smoothstep(0.82, 0.97, veins) * smoothstep(0.35, 1.0, theta);
  albedo = mix(albedo, vec3(0.62, 0.20, 0.18), 0.35 * veins);
#endif
  float limbal = along > 0.0 ? 1.0 - smoothstep(limbus, limbus + 1.6, rho) : 0.0;
  albedo *= 1.0 - 0.35 * limbal;
  float corner = 1.0 - 0.35 * (1.0 - smoothstep(0.27, 0.83, cos_theta));
  vec3 diffuse = hemisphere_ambient(n) * 1.6;
  vec3 ndl = clamp((vec3(dot(n, u_light_dir[0]), dot(n, u_light_dir[1]), dot(n, u_light_dir[2])) + 0.25) * 0.8, 0.0, 1.0);
  diffuse += u_light_col[0] * ndl.x + u_light_col[1] * ndl.y + u_light_col[2] * ndl.z;
  // a moist sheen of the key light (n.h^90 ~ (n.h^32)^3)
  float s = pow32(max(dot(n, normalize(u_light_dir[0] + v)), 0.0));
  float spec = u_light_col[0].g * 0.35 * s * s * s;
  float occ = lid_occlusion(p, e) * corner;
  // The tear meniscus: a wet, bright rim of tears a few tenths of a
  // millimetre high along the lower lid's margin on the globe (Johnson &
  // Murphy 2006: lower meniscus ~0.2-0.3 mm), catching the key light.
  float meniscus = tear_meniscus(p, e);
  return (albedo * diffuse + vec3(spec)) * occ + meniscus * (0.22 * u_light_col[0] + vec3(0.04));
}


// Skin (KIND 0, 5 lid margin, 7 other) at p with unit normal n, display-encoded.
vec3 skin_colour(vec3 p, vec3 n) {
  vec3 v = normalize(u_camera - p);
  // Thin two-sided shells face the viewer.
  if (dot(n, v) < 0.0) n = -n;
  vec3 d0 = p - u_eye_centre[0], d1 = p - u_eye_centre[1];
  bool left = dot(d0, d0) <= dot(d1, d1);
  vec3 rel = left ? d0 : d1;
  float eye_radius = left ? u_eye_radius[0] : u_eye_radius[1];
  vec3 albedo = KIND == 7 ? vec3(0.45, 0.30, 0.28) : u_skin_colour;
  // Wet line: skin within a millimetre of the globe (the lid margin and the
  // tear meniscus) is moist, pinker and strongly specular.
  float len = length(rel);
  float d = len - eye_radius;
  float wet = 1.0 - smoothstep(0.15, 1.1, d);
  if (KIND == 5) wet = max(wet, 0.8);
  albedo = mix(albedo, vec3(0.50, 0.16, 0.14), 0.55 * wet);
  // Socket occlusion: skin close to and behind the globe's front sits in the orbit.
  vec3 axis = left ? u_eye_axis[0] : u_eye_axis[1];
  float socket = (1.0 - smoothstep(0.0, 5.0, d)) * (1.0 - smoothstep(-0.6, 0.2, dot(rel, axis) / max(len, 1e-4)));
  vec3 col = skin_shading(n, v, albedo, wet, 0.5) * (1.0 - 0.5 * socket);
  col = col / (1.0 + 0.25 * col);
  return encode_gamma(col);
}
)";

const char* const mesh_fragment = R"(
in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
#if VERTEX_LIT
in vec3 v_lit;
#endif
out vec4 o_colour;
void main() {
  vec3 p = v_position;
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_camera - p);
  // Thin two-sided parts (skin shells, lashes) face the viewer; eye parts keep
  // their outward normals so the cornea's Fresnel term stays right.
  if ((KIND == 0 || KIND >= 5) && KIND != 8 && dot(n, v) < 0.0) n = -n;
  vec3 d0 = p - u_eye_centre[0], d1 = p - u_eye_centre[1];
  bool left = dot(d0, d0) <= dot(d1, d1);
  int e = left ? 0 : 1;
  vec3 rel = left ? d0 : d1;
  float eye_radius = left ? u_eye_radius[0] : u_eye_radius[1];
  vec3 col;
  float alpha = 1.0;

  if (KIND == 0 || KIND == 5 || KIND == 7) {
#if VERTEX_LIT
    o_colour = vec4(v_lit, 1.0);
#else
    o_colour = vec4(skin_colour(p, n), 1.0);
#endif
    return;
  } else if (KIND == 6) {
    col = vec3(0.02, 0.015, 0.012) * (0.5 + 0.5 * max(dot(n, u_light_dir[0]), 0.0));
  } else if (KIND == 9) {
    // Lash cards: curved, tapered strands (lash_strands above); premultiplied alpha.
    float a = 0.95 * lash_coverage(v_uv, max(fwidth(v_uv), vec2(1e-4))).x;
    if (a < 0.01) discard;
    // dark brown-black hair with a faint sheen of the key light along it
    vec3 lc = vec3(0.022, 0.016, 0.013) * (0.6 + 0.4 * max(dot(n, u_light_dir[0]), 0.0));
    o_colour = vec4(encode_gamma(lc) * a, a);
    return;
  } else {
    vec3 axis = left ? u_eye_axis[0] : u_eye_axis[1];
    vec3 up = left ? u_eye_up[0] : u_eye_up[1];
    float iris_r = left ? u_iris_radius[0] : u_iris_radius[1];
    float along = dot(rel, axis);
    vec3 perp = rel - along * axis;
    float rho = length(perp);                       // distance from the line of sight
    float cos_theta = along / max(length(rel), 1e-4);
    float limbus = left ? u_limbus_radius[0] : u_limbus_radius[1];
    if (KIND == 1) {
      // A sclera that is a whole sphere (scanned heads paint the iris on it) is
      // see-through over the cornea, so the iris part behind it shows.
      if (along > 0.0 && rho < iris_r - 0.05) discard;
      // its inside (seen through a pupil hole of an inner iris globe) is dark
      if (dot(n, v) < 0.0) { o_colour = vec4(0.0, 0.0, 0.0, 1.0); return; }
      col = sclera_shading(p, n, v, e, axis, up, perp, along, cos_theta, rho, limbus);
    } else if (KIND == 2 && dot(n, v) < 0.0) {
      // The inside of a whole-globe iris part, seen only through its pupil hole: dark.
      col = vec3(0.006);
    } else if (KIND == 2 && (along <= 0.0 || rho > iris_r)) {
      // An iris part that is a whole inner globe (scanned heads texture sclera and
      // iris onto it): outside the iris it is sclera.
      col = sclera_shading(p, n, v, e, axis, up, perp, along, cos_theta, rho, limbus);
    } else if (KIND == 2 || KIND == 3) {
      // Iris: radial fibres about the line of sight; black pupil inside.
      float pr = left ? u_pupil_radius[0] : u_pupil_radius[1];
#if HIGH
      if (u_interior == 0) {
        // Depth behind a refracting cornea: the camera sees this point of the
        // iris's plane through the cornea, which bends the ray (aqueous and
        // cornea n = 1.336-1.376; 1.376 here, Le Grand's schematic eye).
        // Follow the ray from the camera toward p into the corneal sphere
        // (centre u_cornea.x along the axis, radius u_cornea.y), refract it,
        // and take the pattern where it meets the plane through p across the
        // axis: seen from the side the iris shifts toward the viewer and the
        // pupil looks larger (the entrance pupil, about 1.13x).
        vec2 cor = left ? u_cornea[0] : u_cornea[1];
        vec3 cc = u_eye_centre[e] + cor.x * axis;
        vec3 dir = -v;
        vec3 oc = u_camera - cc;
        float b = dot(oc, dir), c = dot(oc, oc) - cor.y * cor.y;
        float disc = b * b - c;
        if (disc > 0.0 && cor.y > 0.0) {
          vec3 q = u_camera + (-b - sqrt(disc)) * dir;
          vec3 rd = refract(dir, normalize(q - cc), 1.0 / 1.376);
          float denom = dot(rd, axis);
          if (dot(q - u_eye_centre[e], axis) > along && abs(denom) > 1e-3) {
            vec3 pr3 = q + ((along - dot(q - u_eye_centre[e], axis)) / denom) * rd;
            perp = (pr3 - u_eye_centre[e]) - along * axis;
            rho = length(perp);
          }
        }
      }
#endif
      vec3 right = cross(up, axis);
      float phi = atan(dot(perp, right), dot(perp, up)) / (2.0 * PI) + 0.5;
      float t = clamp((rho - pr) / max(iris_r - pr, 1e-3), 0.0, 1.0);
      vec3 albedo;
      // The pupil is the disc of radius pr (set_pupil_diameters): a pupil
      // part wider than it shows iris outside it.
      if (rho < pr || u_interior == 1) {
        albedo = vec3(0.008);
      } else {
#if HIGH
        float fib = 0.45 * vnoise(vec2(phi * 56.0, t * 2.5), 56.0)
                  + 0.35 * vnoise(vec2(phi * 150.0, t * 5.0 + 7.0), 150.0)
                  + 0.20 * vnoise(vec2(phi * 330.0, t * 9.0 + 3.0), 330.0);
        float crypt = smoothstep(0.68, 0.9, vnoise(vec2(phi * 24.0, t * 4.0 + 11.0), 24.0)) * (1.0 - t);
#else
        float fib = 0.55 * vnoise(vec2(phi * 56.0, t * 2.5), 56.0) + 0.45 * vnoise(vec2(phi * 150.0, t * 5.0 + 7.0), 150.0);
        float crypt = 0.0;
#endif
        albedo = u_iris_colour * (0.55 + 0.9 * fib);
        // collarette: a paler, warmer ring a third of the way out
        float q = (t - 0.32) / 0.09;
        float coll = exp2(-1.4427 * q * q);
        albedo = mix(albedo, albedo * 1.35 + vec3(0.09, 0.06, 0.01), 0.6 * coll);
        // warm pupillary zone, dark pupillary ruff and dark limbal ring
        albedo = mix(albedo, vec3(0.25, 0.16, 0.06), 0.45 * (1.0 - smoothstep(0.05, 0.3, t)));
        albedo *= 1.0 - 0.85 * (1.0 - smoothstep(0.0, 0.05, t));
        albedo *= 1.0 - 0.6 * crypt;
        albedo *= 1.0 - 0.7 * smoothstep(0.78, 1.0, t);
      }
      vec3 diffuse = hemisphere_ambient(axis) * 2.0;
      // the iris is lit through the cornea: use the eye's axis, softly
      vec3 m = normalize(axis + n);
      vec3 ndl = clamp((vec3(dot(m, u_light_dir[0]), dot(m, u_light_dir[1]), dot(m, u_light_dir[2])) + 0.4) / 1.4, 0.0, 1.0);
      diffuse += u_light_col[0] * ndl.x + u_light_col[1] * ndl.y + u_light_col[2] * ndl.z;
      col = albedo * diffuse * lid_occlusion(p, e);
    } else {
      // Cornea (4) or a wet film (8): clear; Fresnel reflection of a soft studio and
      // a sharp highlight of each light; premultiplied alpha.
      vec3 r = reflect(-v, n);
      float f0 = KIND == 4 ? 0.025 : 0.02;
      float g = 1.0 - max(dot(n, v), 0.0);
      float g2 = g * g;
      float fres = f0 + (1.0 - f0) * g2 * g2 * g;
      vec3 env = mix(vec3(0.03, 0.03, 0.035), vec3(0.55, 0.58, 0.62), smoothstep(-0.2, 0.7, r.y));
      // rl^900 and rl^60 as exp(n (rl - 1)) near rl = 1, where they are not tiny
      vec3 rl = vec3(dot(r, u_light_dir[0]), dot(r, u_light_dir[1]), dot(r, u_light_dir[2]));
      // The sharp catch light of the cornea is reflected about a sphere
      // centred where the cornea's centre of curvature sits with the eye at
      // rest (u_catch_centre, fixed in the head): it lies where that normal
      // bisects light and view, a point that does not move however the eye
      // turns, so it stays put while the iris moves under it (the true
      // corneal reflex, about the turning cornea, moves about half as far as
      // the pupil).
      vec3 rs = KIND == 4 ? reflect(-v, normalize(p - (left ? u_catch_centre[0] : u_catch_centre[1]))) : r;
      vec3 rls = vec3(dot(rs, u_light_dir[0]), dot(rs, u_light_dir[1]), dot(rs, u_light_dir[2]));
      vec3 sharp = exp2(min(rls - 1.0, 0.0) * 1298.4) * step(0.0, rls);
      vec3 broad = exp2(min(rl - 1.0, 0.0) * 86.56) * step(0.0, rl);
      vec3 k = 3.0 * sharp + 0.25 * broad;
      vec3 spec = u_light_col[0] * k.x + u_light_col[1] * k.y + u_light_col[2] * k.z;
      // the tear meniscus runs on over the cornea
      if (KIND == 4) spec += tear_meniscus(p, e) * (0.22 * u_light_col[0] + vec3(0.04));
      float occ = lid_occlusion(p, e);
      spec *= occ;
      env *= occ;
      float strength = KIND == 4 ? 1.0 : 0.6;
      col = (env * fres + spec) * strength;
      alpha = clamp(fres * strength + max(max(spec.r, spec.g), spec.b), 0.0, 1.0);
      o_colour = vec4(encode_gamma(col) * alpha, alpha);
      return;
    }
  }
  // simple filmic-ish shoulder, then gamma
  col = col / (1.0 + 0.25 * col);
  o_colour = vec4(encode_gamma(col), alpha);
}
)";

const char* const lash_strands = R"(
// Lash strands on a card in (s, t) (lash_strands.hpp): s along the lid (mm),
// t from root 0 to tip 1. Strands sit about every 0.85 mm of a card (with
// the scan's three stacked cards about every 0.3 mm: a hundred or so along an
// upper lid; the lower lid half as many); each leans and curls by its own
// random amounts, is 0.75 to 1 of the card long (lower 0.5 to 0.75), and
// tapers from about 0.1 mm at the root to
// nothing at its tip (Na et al. 2006: lash diameter ~0.1 mm), so it is one
// unbroken, thinning stroke, anti-aliased with the pixel's size in s (`aa`).
// Per strand randoms without sin() (dear on llvmpipe): one hash of the
// strand's cell, then cheap fractional stirs of it.
vec4 lash_random(float cell) {
  vec4 p = fract(vec4(cell) * vec4(0.1031, 0.1030, 0.0973, 0.1099));
  p += dot(p, p.wzxy + 33.33);
  return fract((p.xxyz + p.yzzw) * p.zywx);
}
// x: the coverage (opacity) at st; y: 1 where a strand passes through the
// pixel (the mask's lash). A strand is never drawn thinner than about a
// pixel: narrower, it keeps a pixel's width and fades (opacity scaled by its
// true width over the drawn one), so it never breaks into dots between pixel
// centres; the mask takes it while that fade is above a fifth.
vec2 lash_coverage(vec2 st, vec2 aa2) {
  // s > 0 is the upper lid (above the eye's axis), s < 0 the lower: lower
  // lashes are fewer and shorter (about half as many, half as long).
  bool upper = st.x > 0.0;
  float spacing = upper ? 0.85 : 1.7;   // per card; scanned heads stack about three
  float s = st.x, t = clamp(st.y, 0.0, 1.0);
  float cell = floor(s / spacing);
  float alpha = 0.0, hit = 0.0;
  for (int k = -1; k <= 1; ++k) {
    float c = cell + float(k);
    vec4 h = lash_random(c);
    float root = (c + 0.15 + 0.7 * h.x) * spacing;
    float len = (upper ? 0.75 : 0.5) + 0.25 * h.y;
    float lean = (h.z - 0.5) * 0.6;                          // mm of sideways lean at the tip
    float curl = (h.w - 0.5) * 0.5;                          // mm of bend, quadratic in t
    float u = t / len;                                       // 0 root .. 1 tip of this strand
    if (u > 1.0) continue;
    float centre = root + lean * u + curl * u * u;
    // a pixel's extent across the strand: its size in s, plus how far the
    // strand's centre moves within it (a card seen edge-on packs much of a
    // strand's length into one pixel)
    float aa = aa2.x + abs((lean + 2.0 * curl * u) / len) * aa2.y;
    float half_width = 0.045 * sqrt(1.0 - u) * (0.8 + 0.4 * fract(h.x * 7.0 + h.y));
    float drawn = max(half_width, 0.6 * aa);
    float fade = half_width / drawn;
    float g = 1.0 - smoothstep(drawn - 0.5 * aa, drawn + 0.5 * aa, abs(s - centre));
    alpha = max(alpha, g * fade);
    hit = max(hit, step(0.5, g) * step(0.2, fade));
  }
  return vec2(alpha, hit);
}
)";

const char* const mask_fragment = R"(
in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
out vec4 o_colour;
uniform int u_label;
uniform int u_interior;
uniform int u_lash_card;  // 1 while lash cards are drawn: their strands only
uniform vec3 u_eye_centre[2];
uniform vec3 u_eye_axis[2];
uniform float u_iris_radius[2];
uniform float u_pupil_radius[2];
void main() {
  if (u_label == 2) {  // sclera: see-through over the iris, as in the shaded pass
    vec3 p = v_position;
    int e = distance(p, u_eye_centre[0]) <= distance(p, u_eye_centre[1]) ? 0 : 1;
    vec3 rel = p - u_eye_centre[e];
    float along = dot(rel, u_eye_axis[e]);
    if (along > 0.0 && length(rel - along * u_eye_axis[e]) < u_iris_radius[e] - 0.05) discard;
  }
  if (u_lash_card == 1 && lash_coverage(v_uv, max(fwidth(v_uv), vec2(1e-4))).y < 0.5) discard;
  int label = u_label;
  if (u_label == 4 && u_interior == 0) {  // a pupil part: iris outside the drawn pupil, as in the shaded pass
    vec3 p = v_position;
    int e = distance(p, u_eye_centre[0]) <= distance(p, u_eye_centre[1]) ? 0 : 1;
    vec3 rel = p - u_eye_centre[e];
    float along = dot(rel, u_eye_axis[e]);
    if (length(rel - along * u_eye_axis[e]) >= u_pupil_radius[e]) label = 3;
  }
  if (u_label == 3) {  // iris parts that are whole inner globes: sclera outside the iris
    vec3 p = v_position;
    int e = distance(p, u_eye_centre[0]) <= distance(p, u_eye_centre[1]) ? 0 : 1;
    vec3 rel = p - u_eye_centre[e];
    float along = dot(rel, u_eye_axis[e]);
    float rho = length(rel - along * u_eye_axis[e]);
    if (along <= 0.0 || rho > u_iris_radius[e]) label = 2;
    else if (rho < u_pupil_radius[e]) label = 4;  // the drawn pupil, as in the shaded pass
  }
  o_colour = vec4(float(label) / 255.0, 0.0, 0.0, 1.0);
}
)";

const char* const background_vertex = R"(#version 330 core
out float v_height;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  v_height = p.y * 0.5 + 0.5;
  gl_Position = vec4(p, 1.0, 1.0);
}
)";

const char* const background_fragment = R"(#version 330 core
in float v_height;
out vec4 o_colour;
uniform vec3 u_top;
uniform vec3 u_bottom;
void main() { o_colour = vec4(mix(u_bottom, u_top, clamp(v_height, 0.0, 1.0)), 1.0); }
)";

std::string mesh_source(int kind, bool high, bool vertex_stage) {
  // Fast quality lights the skin per vertex: the scanned head's skin is
  // dense enough (about 1 mm apart around the eyes) and per-fragment skin
  // shading was the largest cost of a close-up on llvmpipe.
  const bool skin = kind == shade_skin || kind == shade_lid_margin || kind == shade_other;
  const bool vertex_lit = !high && skin;
  std::string s = "#version 330 core\n#define KIND " + std::to_string(kind) + "\n#define HIGH " + (high ? "1" : "0") +
                  "\n#define VERTEX_LIT " + (vertex_lit ? "1" : "0") + "\n";
  s += mesh_common;
  if (!vertex_stage) s += lash_strands;
  s += vertex_stage ? mesh_vertex : mesh_fragment;
  return s;
}

}  // namespace palpebra::render::shaders
