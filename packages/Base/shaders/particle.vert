// Particle billboards: corners already placed facing the camera on the CPU.
layout(location = 0) in vec3 aPosition;
layout(location = 3) in vec2 aUv;
layout(location = 4) in vec4 aColour;

uniform mat4 uViewProjection;

out vec2 vUv;
out vec4 vColour;

void main() {
    vUv = aUv;
    vColour = aColour;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
