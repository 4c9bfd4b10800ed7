# fitting library: see fitting/fitting.h
