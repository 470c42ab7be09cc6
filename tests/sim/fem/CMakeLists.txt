mfem_add_tests(fem mfem::fem mfem::mesh)
