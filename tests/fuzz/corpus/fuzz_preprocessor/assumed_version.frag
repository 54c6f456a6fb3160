// no version: 450 compatibility assumed
#line 10 2
void main() { gl_FragColor = vec4(1.0); }
