// The fragment side of mesh.vert's outputs, gathered for materialSurface.
in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexcoord;
#ifdef HAS_TEXCOORD_1
in vec2 vTexcoord1;
#endif
#ifdef HAS_VERTEX_COLORS
in vec4 vColor;
#endif
#ifdef HAS_NORMAL_MAPS
in vec3 vLocalNormal;
in vec4 vLocalTangent;
#endif

MeshFragment meshFragment() {
  MeshFragment f;
  f.p = vPosition;
  f.normal = vNormal;
  f.uv = vTexcoord;
#ifdef HAS_TEXCOORD_1
  f.uv1 = vTexcoord1;
#endif
#ifdef HAS_VERTEX_COLORS
  f.color = vertexColors() ? vColor : vec4(1.0);
#else
  f.color = vec4(1.0);
#endif
#ifdef HAS_NORMAL_MAPS
  f.localNormal = vLocalNormal;
  f.localTangent = vLocalTangent;
#endif
  return f;
}
