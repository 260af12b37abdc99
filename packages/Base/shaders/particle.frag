in vec2 vUv;
in vec4 vColour;

uniform sampler2D uDiffuse;

layout(location = 0) out vec4 fragColour;

void main() {
    fragColour = texture(uDiffuse, vUv) * vColour;
}
