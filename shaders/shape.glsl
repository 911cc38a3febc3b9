// shape.glsl - filled shapes, one variant per SHAPE: 1 disc (fill plus outline ring), 2 convex
// polygon (edges from a buffer texture), 3 arrow (shaft plus triangular head in one quad). Each
// pixel is shaded once per shape, so translucent shapes blend once.

uniform samplerBuffer u_edges; // polygon edges: outward normal xy, offset c (n.p = c on the edge)

flat VARY vec4 v_color;  // fill colour (straight alpha)
flat VARY vec4 v_color2; // disc: outline colour; arrow: dash on, off (px)
flat VARY vec4 v_p;      // disc: centre, radius, outline width; polygon: first edge, edge count;
                         // arrow: start a, end b
flat VARY vec4 v_q;      // arrow: shaft half width, head length, head half width, alpha scale

#ifdef MECH_VERTEX
layout(location = 0) in vec2 a_pos; // quad corner, px
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec4 a_color2;
layout(location = 3) in vec4 a_p;
layout(location = 4) in vec4 a_q;

void main()
{
    v_color = a_color;
    v_color2 = a_color2;
    v_p = a_p;
    v_q = a_q;
    gl_Position = mech_clip(a_pos);
}
#endif

#ifdef MECH_FRAGMENT
#if SHAPE == 1
// fill up to the radius, then the outline ring centred on the radius composited over it
vec4 shade(vec2 p)
{
    float d = length(p - v_p.xy);
    float fa = v_color.a * clamp(v_p.z + 0.5 - d, 0.0, 1.0);
    float ow = v_p.w;
    if (ow <= 0.0)
        return vec4(v_color.rgb, fa);
    float ra = v_color2.a * mech_band(d - v_p.z, 0.5 * max(ow, 1.0)) * min(ow, 1.0);
    float a = ra + fa * (1.0 - ra);
    vec3 rgb = a > 0.0 ? (v_color2.rgb * ra + v_color.rgb * fa * (1.0 - ra)) / a : v_color.rgb;
    return vec4(rgb, a);
}
#elif SHAPE == 2
vec4 shade(vec2 p)
{
    int first = int(v_p.x);
    int n = int(v_p.y);
    float outside = 0.0;
    for (int i = 0; i < n; i++) {
        vec4 e = texelFetch(u_edges, first + i);
        outside += mech_outside(dot(e.xy, p) - e.z);
    }
    return vec4(v_color.rgb, v_color.a * clamp(1.0 - outside, 0.0, 1.0));
}
#elif SHAPE == 3
// in the arrow's frame: u along a->b, v across; the head's tip sits exactly at b
vec4 shade(vec2 p)
{
    vec2 d = v_p.zw - v_p.xy;
    float len = length(d);
    vec2 t = len > 0.0 ? d / len : vec2(1.0, 0.0);
    float u = dot(p - v_p.xy, t);
    float v = dot(p - v_p.xy, vec2(-t.y, t.x));
    float hw = v_q.x, hl = v_q.y, hh = v_q.z;
    // shaft: round-capped segment from a to halfway into the head
    float uc = clamp(u, 0.0, len - 0.5 * hl);
    float cov = clamp(hw + 0.5 - length(vec2(u - uc, v)), 0.0, 1.0) * v_q.w;
    if (v_color2.x > 0.0)
        cov *= mech_dash(u, v_color2.xy);
    if (hl > 0.0) {
        // head: base edge across the shaft, two sides meeting at the tip
        float k = inversesqrt(hh * hh + hl * hl);
        float outside = mech_outside(len - hl - u);
        outside += mech_outside((hh * (u - len) + hl * v) * k);
        outside += mech_outside((hh * (u - len) - hl * v) * k);
        cov = max(cov, clamp(1.0 - outside, 0.0, 1.0));
    }
    return vec4(v_color.rgb, v_color.a * cov);
}
#endif

void main()
{
    vec4 c = shade(mech_pixel());
    if (c.a <= 0.0)
        discard;
    o_color = c;
}
#endif
