/* The smallest complete GLSL 1.10 vertex shader for sphere mapping with Phong lighting: the
 * thesis's §2.3 sphere-map vertex shader as printed, plus two varyings that carry the eye-space
 * position and normal to the per-fragment lighting. (The thesis gives only the lighting equation,
 * not this shader.) */
varying vec3 eyePosition;
varying vec3 eyeNormal;

void main()
{
    gl_Position = ftransform();

    gl_TexCoord[0] = gl_MultiTexCoord0;

    vec3 U = normalize( vec3(gl_ModelViewMatrix * gl_Vertex) );
    vec3 N = normalize( gl_NormalMatrix * gl_Normal );
    vec3 R = reflect( U, N );
    float m = 2.0 * sqrt( R.x*R.x + R.y*R.y + (R.z+1.0)*(R.z+1.0) );
    gl_TexCoord[1].s = R.x/m + 0.5;
    gl_TexCoord[1].t = R.y/m + 0.5;

    eyePosition = vec3(gl_ModelViewMatrix * gl_Vertex);
    eyeNormal = gl_NormalMatrix * gl_Normal;
}
