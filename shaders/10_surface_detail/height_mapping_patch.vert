#version 430
// Step 10.5, tessellation variant: the mesh's vertices only carry their uv to the patches; the
// tessellation evaluation shader places and displaces every vertex.
layout (location=2) in vec2 texCoord;
out vec2 vertUv;

void main(void)
{   vertUv = texCoord;
}
