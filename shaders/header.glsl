// header.glsl - shared by every program, inserted after "#version 330 core" and the variant's
// #define block (which also sets MECH_VERTEX or MECH_FRAGMENT). Positions are draw-list pixels:
// origin top-left, y down; colours are straight alpha and blended as stored.

uniform vec2 u_viewport; // output size in px

// one declaration for both stages: "out" in the vertex shader, "in" in the fragment shader
#ifdef MECH_VERTEX
#define VARY out
#else
#define VARY in
#endif

#ifdef MECH_VERTEX
// draw-list pixels to clip space
vec4 mech_clip(vec2 px)
{
    return vec4(px.x * 2.0 / u_viewport.x - 1.0, 1.0 - px.y * 2.0 / u_viewport.y, 0.0, 1.0);
}
#endif

#ifdef MECH_FRAGMENT
layout(location = 0) out vec4 o_color;

// centre of this fragment's pixel in draw-list pixels
vec2 mech_pixel()
{
    return vec2(gl_FragCoord.x, u_viewport.y - gl_FragCoord.y);
}

// box-filter coverage of a pixel by the band |d| <= hw (hw >= 0.5)
float mech_band(float d, float hw)
{
    return clamp(hw + 0.5 - abs(d), 0.0, 1.0);
}

// coverage along a dash pattern at arc length s: on for [0, on), off for [on, on + off)
float mech_dash(float s, vec2 dash)
{
    float period = dash.x + dash.y;
    float ph = s - period * floor(s / period);
    float inside = ph < dash.x ? min(ph, dash.x - ph) : -min(ph - dash.x, period - ph);
    return clamp(inside + 0.5, 0.0, 1.0);
}

// how far outside a half-plane edge a pixel reaches (signed distance sd, > 0 outside), 0..1;
// a convex shape's coverage is 1 minus the sum over its edges (exact along edges, thin slabs)
float mech_outside(float sd)
{
    return clamp(sd + 0.5, 0.0, 1.0);
}
#endif
