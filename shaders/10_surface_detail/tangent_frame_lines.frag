#version 430
// Step 10.2's `frames` view: the segment's colour, unlit.
in vec3 lineColor;
out vec4 fragColor;

void main(void)
{   fragColor = vec4(lineColor, 1.0);
}
