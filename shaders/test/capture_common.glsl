vec4 transformValue(vec4 v, float s, int id) { return v * s + vec4(float(id)); }
