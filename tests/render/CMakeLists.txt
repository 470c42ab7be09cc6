mfem_add_tests(render mfem::render mfem::mesh)
