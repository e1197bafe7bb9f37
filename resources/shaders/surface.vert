#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float value; // the analysed value at the vertex (curvature maps)
uniform mat4 viewProjection;
out vec3 worldPosition;
out vec3 worldNormal;
out float analysisValue;
void main() {
    worldPosition = position;
    worldNormal = normal;
    analysisValue = value;
    gl_Position = viewProjection * vec4(position, 1.0);
}
