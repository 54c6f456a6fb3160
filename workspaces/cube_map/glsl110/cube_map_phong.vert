/* The smallest complete GLSL 1.10 vertex shader for cube mapping with Phong lighting: the
 * thesis's §2.4 cube-map vertex shader as printed, plus two varyings that carry the eye-space
 * position and normal to the per-fragment lighting (the thesis gives only the equation). */

// matrica koja određuje položaj vrha u odnosu na okolinu
uniform mat4 ModelWorld4x4;
// pozicija pogleda u odnosu na okolinu
uniform vec4 mViewPosition;

varying vec3 eyePosition;
varying vec3 eyeNormal;

void main( void )
{
    gl_Position = ftransform();

    // podmatrica za transformaciju normale
    mat3 ModelWorld3x3 = mat3( vec3( ModelWorld4x4[0]),
                               vec3( ModelWorld4x4[1]),
                               vec3( ModelWorld4x4[2]) );

    // pozicija u odnosu na okolinu
    vec4 WorldPos = ModelWorld4x4 * gl_Vertex;

    // normala u odnosu na okolinu
    vec3 N = normalize( ModelWorld3x3 * gl_Normal );

    // vektor pogleda u odnosu na okolinu
    vec3 Eye = normalize( WorldPos.xyz - mViewPosition.xyz );

    // vektor odbijanja svjetlosti
    gl_TexCoord[1].xyz = reflect( Eye, N );

    gl_TexCoord[0].xy = gl_MultiTexCoord0.xy;

    eyePosition = vec3(gl_ModelViewMatrix * gl_Vertex);
    eyeNormal = gl_NormalMatrix * gl_Normal;
}
