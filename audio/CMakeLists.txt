# audio library: see audio/audio.h
