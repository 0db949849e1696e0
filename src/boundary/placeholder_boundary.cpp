// layer boundary
