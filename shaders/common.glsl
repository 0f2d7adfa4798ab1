// Shared GLSL header: version and precision for every cardio4d program.
#version 330 core
precision highp float;
