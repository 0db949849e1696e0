// layer physics
