// stroke.glsl - polyline segments: one quad per segment, coverage from the distance to the
// segment, so joins and caps come out ROUND. Variant DASHED (0/1) adds the dash pattern by arc
// length. Each draw holds polylines whose boxes do not overlap, drawn twice so every pixel
// blends once per polyline, with its largest coverage:
// - alpha path (opaque framebuffer): pass 1 keeps 1 - max alpha in the destination alpha (MIN
//   blend), pass 2 (variant RESOLVE) blends the colour by it and resets the alpha to 1;
// - depth path (otherwise): pass 1 keeps the best fragment's depth, pass 2 blends the fragment
//   whose depth equals it, once (stencil).

uniform float u_depth_base; // depth path: this draw's depth band top, in 1 / (2^24 - 1)
uniform float u_alpha_path; // 1: coverage pass of the alpha path, writes 1 - alpha

flat VARY vec4 v_seg;   // segment end points p0, p1
flat VARY vec4 v_attr;  // alpha multiplier at p0, at p1; polyline arc length at p0, at p1
flat VARY vec4 v_color; // straight-alpha stroke colour
flat VARY vec4 v_style; // drawn half width (>= 0.5 px), alpha scale, dash on, dash off (px)

#ifdef MECH_VERTEX
layout(location = 0) in vec4 a_seg;
layout(location = 1) in vec4 a_attr;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec4 a_style;

void main()
{
    vec2 d = a_seg.zw - a_seg.xy;
    float len = length(d);
    vec2 t = len > 0.0 ? d / len : vec2(1.0, 0.0);
    vec2 n = vec2(-t.y, t.x);
    // the quad covers every pixel centre with nonzero coverage: within half width + 0.5
    float ext = a_style.x + 0.5 + 1.0 / 64.0;
    // vertices come as 4 per segment (indices 4k + 0..3): bit 0 = p1 end, bit 1 = left side
    int corner = gl_VertexID & 3;
    vec2 pos = (corner & 1) != 0 ? a_seg.zw + t * ext : a_seg.xy - t * ext;
    pos += n * ((corner & 2) != 0 ? ext : -ext);
    v_seg = a_seg;
    v_attr = a_attr;
    v_color = a_color;
    v_style = a_style;
    gl_Position = mech_clip(pos);
}
#endif

#if defined(MECH_FRAGMENT) && RESOLVE
// alpha path, colour pass: the blend takes the coverage from the destination alpha
void main()
{
    o_color = vec4(v_color.rgb, 1.0);
}
#elif defined(MECH_FRAGMENT)
void main()
{
    vec2 p = mech_pixel();
    vec2 p0 = v_seg.xy;
    vec2 d = v_seg.zw - p0;
    float l2 = dot(d, d);
    // parameter of the nearest point on the segment (unclamped for the dash phase)
    float tu = l2 > 0.0 ? dot(p - p0, d) / l2 : 0.0;
    float tc = clamp(tu, 0.0, 1.0);
    float cov = clamp(v_style.x + 0.5 - length(p - p0 - d * tc), 0.0, 1.0);
#if DASHED
    cov *= mech_dash(mix(v_attr.z, v_attr.w, tu), v_style.zw);
#endif
    float a = cov * mix(v_attr.x, v_attr.y, tc) * v_style.y;
    if (a <= 0.0)
        discard;
    // depth path: larger coverage = nearer, so the depth pass keeps the best fragment
    gl_FragDepth = (u_depth_base - 4.0 * floor(a * 255.0 + 0.5)) / 16777215.0;
    // alpha path: a MIN blend keeps 1 - the largest alpha in the destination alpha
    o_color = vec4(v_color.rgb, u_alpha_path > 0.5 ? 1.0 - v_color.a * a : v_color.a * a);
}
#endif
