#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
in float analysisValue;
uniform vec3 eye;
// Orthographic views: every ray has one direction, as the ray tracer's parallel rays do.
uniform bool orthographic;
uniform vec3 forward;
uniform vec3 diffuse;
uniform vec3 specular;
uniform float exponent;
uniform vec3 ambient;
// Every light of the scene, however many: texel 2i is light i's position, 2i + 1 its colour.
uniform samplerBuffer lights;
uniform int lightCount;
uniform vec3 tint;
// Analysis shading, the ray tracer's maps (render/Analysis.cpp): 0 lighting, 1 curvature
// (diverging blue - white - red over +-analysisRange), 2 zebra, 3 isophotes, 4 normals.
uniform int analysisMode;
uniform float analysisRange;
uniform float stripes;
uniform vec3 stripeAxis;
out vec4 fragColor;
vec3 diverging(float t) {
    t = clamp(t, -1.0, 1.0);
    return t < 0.0 ? mix(vec3(1.0), vec3(0.05, 0.25, 0.9), -t) : mix(vec3(1.0), vec3(0.9, 0.08, 0.05), t);
}
vec3 toSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
void main() {
    vec3 n = normalize(worldNormal);
    vec3 v = orthographic ? -forward : normalize(eye - worldPosition);
    if (dot(n, v) < 0.0) n = -n;
    if (analysisMode == 1) {
        fragColor = vec4(toSrgb(diverging(analysisValue / analysisRange)), 1.0);
        return;
    }
    if (analysisMode == 2) {
        vec3 r = reflect(-v, n);
        float phase = acos(clamp(dot(r, normalize(stripeAxis)), -1.0, 1.0)) / 3.14159265358979 * stripes;
        fragColor = vec4(toSrgb(vec3(mod(phase, 2.0) < 1.0 ? 0.9 : 0.02)), 1.0);
        return;
    }
    if (analysisMode == 3) {
        float band = floor(dot(n, v) * stripes);
        fragColor = vec4(toSrgb(vec3(mod(band, 2.0) < 0.5 ? 0.85 : 0.1)), 1.0);
        return;
    }
    if (analysisMode == 4) {
        fragColor = vec4(toSrgb(0.5 * (n + 1.0)), 1.0);
        return;
    }
    vec3 c = ambient * diffuse;
    for (int i = 0; i < lightCount; ++i) {
        vec3 lightPosition = texelFetch(lights, 2 * i).xyz;
        vec3 lightColor = texelFetch(lights, 2 * i + 1).xyz;
        vec3 l = normalize(lightPosition - worldPosition);
        float ndl = dot(n, l);
        if (ndl > 0.0) {
            vec3 h = normalize(l + v);
            c += lightColor * (diffuse * ndl + specular * pow(max(dot(n, h), 0.0), exponent));
        }
    }
    fragColor = vec4(toSrgb(c) + tint, 1.0);
}
