# speechmap library: see speechmap/speechmap.h
