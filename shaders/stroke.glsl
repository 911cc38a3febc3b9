// stroke.glsl - polyline segments: one quad per segment, coverage from the distance to the
// segment, so joins and caps come out ROUND. Variant DASHED (0/1) adds the dash pattern by arc
// length. Drawn twice per polyline with the same program: a depth pass where the fragment with
// the largest coverage wins, then a colour pass blending only that fragment, once per pixel.

uniform vec4 u_color;        // straight-alpha stroke colour
uniform float u_half_width;  // drawn half width, px (>= 0.5)
uniform float u_alpha_scale; // alpha factor for lines thinner than 1 px (their width), else 1
uniform vec2 u_dash;         // dash on, off in px (DASHED only)
uniform float u_depth_base;  // this polyline's depth band top, in units of 1 / (2^24 - 1)

flat VARY vec4 v_seg;  // segment end points p0, p1
flat VARY vec4 v_attr; // alpha multiplier at p0, at p1; polyline arc length at p0, at p1

#ifdef MECH_VERTEX
layout(location = 0) in vec4 a_seg;  // p0.xy, p1.xy
layout(location = 1) in vec4 a_attr; // alpha0, alpha1, arc length at p0, at p1

void main()
{
    vec2 d = a_seg.zw - a_seg.xy;
    float len = length(d);
    vec2 t = len > 0.0 ? d / len : vec2(1.0, 0.0);
    vec2 n = vec2(-t.y, t.x);
    // the quad covers every pixel centre with nonzero coverage: within half width + 0.5
    float ext = u_half_width + 0.5 + 1.0 / 64.0;
    // vertices come as 4 per segment (indices 4k + 0..3): bit 0 = p1 end, bit 1 = left side
    int corner = gl_VertexID & 3;
    vec2 pos = (corner & 1) != 0 ? a_seg.zw + t * ext : a_seg.xy - t * ext;
    pos += n * ((corner & 2) != 0 ? ext : -ext);
    v_seg = a_seg;
    v_attr = a_attr;
    gl_Position = mech_clip(pos);
}
#endif

#ifdef MECH_FRAGMENT
void main()
{
    vec2 p = mech_pixel();
    vec2 p0 = v_seg.xy;
    vec2 d = v_seg.zw - p0;
    float l2 = dot(d, d);
    // parameter of the nearest point on the segment (unclamped for the dash phase)
    float tu = l2 > 0.0 ? dot(p - p0, d) / l2 : 0.0;
    float tc = clamp(tu, 0.0, 1.0);
    float cov = clamp(u_half_width + 0.5 - length(p - p0 - d * tc), 0.0, 1.0);
#if DASHED
    cov *= mech_dash(mix(v_attr.z, v_attr.w, tu), u_dash);
#endif
    float a = cov * mix(v_attr.x, v_attr.y, tc) * u_alpha_scale;
    if (a <= 0.0)
        discard;
    // larger coverage = nearer, so the depth pass keeps the best fragment of this polyline
    gl_FragDepth = (u_depth_base - 4.0 * floor(a * 255.0 + 0.5)) / 16777215.0;
    o_color = vec4(u_color.rgb, u_color.a * a);
}
#endif
