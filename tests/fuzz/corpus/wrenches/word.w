1 0 0
fx fy tau
