#version 330 core
in vec3 vertexColor;
uniform bool roundPoints;
out vec4 fragColor;
void main() {
    if (roundPoints && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
    fragColor = vec4(vertexColor, 1.0);
}
