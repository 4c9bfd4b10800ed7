# Tests of the image library: PNG files, text, lines and dots, resampling, and video
# frames decoded by ffmpeg (from a clip ffmpeg makes of a known test pattern).
phonoscope_test(image_tests SOURCES image_test.cpp LIBS phonoscope_image)
