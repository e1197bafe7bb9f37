#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 viewProjection;
uniform float pointSize;
out vec3 vertexColor;
void main() {
    vertexColor = color;
    gl_PointSize = pointSize;
    gl_Position = viewProjection * vec4(position, 1.0);
}
