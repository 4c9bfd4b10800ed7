# render library: see render/render.h
