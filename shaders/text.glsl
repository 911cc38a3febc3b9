// text.glsl - glyph quads sampling the renderer's GL_R8 coverage atlas. Quads snapped to whole
// pixels (v_snap = 1) map each pixel onto one texel exactly (texelFetch); rotated ones at other
// angles sample bilinearly over a 1-texel zero border.

uniform sampler2D u_atlas;  // glyph coverage, one channel
uniform vec2 u_atlas_size;  // atlas size in texels

VARY vec2 v_uv;            // atlas position in texels
flat VARY vec4 v_color;    // straight-alpha text colour
flat VARY float v_snap;    // 1: pixel-aligned quad

#ifdef MECH_VERTEX
layout(location = 0) in vec2 a_pos;   // px
layout(location = 1) in vec2 a_uv;    // texels
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_snap;

void main()
{
    v_uv = a_uv;
    v_color = a_color;
    v_snap = a_snap;
    gl_Position = mech_clip(a_pos);
}
#endif

#ifdef MECH_FRAGMENT
void main()
{
    float cov = v_snap > 0.5 ? texelFetch(u_atlas, ivec2(floor(v_uv)), 0).r
                             : texture(u_atlas, v_uv / u_atlas_size).r;
    if (cov <= 0.0)
        discard;
    o_color = vec4(v_color.rgb, v_color.a * cov);
}
#endif
