# Default scenario (until dynamics land): convergence of the Loop limit surface of a
# fitted icosphere towards the sphere of radius `radius`.
radius: 1.0                 # sphere radius (length unit of the report)
levels: [1, 2, 3, 4, 5]     # icosphere refinement levels, 10*4^level + 2 control vertices
quadrature_points: 6        # triangle rule: 1, 3, 6, 7 or 12 points
