float f() {
  // a comment
  float x = 1.0;
  return x + undefinedSymbol;
}
