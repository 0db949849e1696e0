// layer core
