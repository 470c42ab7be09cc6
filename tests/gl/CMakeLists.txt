mfem_add_tests(gl mfem::gl)
