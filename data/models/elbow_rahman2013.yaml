# Rahman 2013 multibody elbow in the dynamic tester (seed rahman2013_elbow_multibody_model; digest
# ../shared/spec/rahman2013.md). Read by `jointload elbow` (upperlimb/elbow_description.hpp: frames
# and units; unknown keys are errors).
#
# RECONSTRUCTED GEOMETRY. Rahman segmented the three cadaver elbows from CT/MRI; the documents give
# no bone shapes, attachment coordinates, masses or tester dimensions. Everything geometric below is
# a reconstruction of a generic LEFT elbow (specimens 1 and 3 are left elbows; specimen 2, a right
# elbow, is run on the same left geometry), from:
#  - frames: Rahman 3.2 (humerus origin at the capitellum centre, +Z medial along the flexion axis,
#    +X toward the humeral head, +Y = Z x X, here posterior; ulna origin at the sigmoid-notch centre,
#    radius origin at the radial-head centre; body-fixed 1-2-3 angles);
#  - trochlea: the radius of curvature in the flexion plane at the apex of Engin & Moeinzadeh's
#    1982 Table 2 trochlea fit (data/surfaces/engin1982_surfaces_3d.csv, y = f(x, z) in cm,
#    a20 = -0.4083 /cm: r = 1 / (2 |a20|) = 12.2 mm). Engin's trochlear-notch fit (a20 = -0.5579 /cm,
#    9.0 mm) is not congruent with it at the apex, and Engin gives neither fit's placement relative
#    to the capitellum, so the notch is made congruent: two spherical sockets (lateral and medial
#    halves of the notch) of the trochlea radius plus a clearance, 10 mm apart on the flexion axis
#    (a compliant hinge). The polynomial patches themselves are not used as contact surfaces;
#  - capitellum 10 mm and radial head rim 11 mm: sphere fits of typical adult bones (Rahman fits
#    spheres to both; no radii are printed); the radial fovea is a socket on the capitellum, the
#    radial notch of the ulna with the annular ligament a bore holding the radial head rim (two
#    balls 10 mm apart along the radius so the bore also holds the head's axis);
#  - surfaces: a ball or cavity may be a triangle mesh instead (`shape: mesh, file: X.stl`, STL in
#    the body frame in mm, relative to this file; contact through FCL; the bone under its cartilage
#    is the mesh moved in along its vertex normals), e.g. the reconstructed capitellum mesh given
#    as a comment at `humeroradial` below; the analytic shapes are the default;
#  - cartilage: uniform thickness (Rahman's own simplification), 1 mm per side, the bone surfaces
#    under it the same shapes offset by it (bone-bone pairs, Table 3.5 bone law);
#  - ligament origins and insertion sites: anatomical descriptions (LUCL lateral epicondyle to the
#    supinator crest, passing behind the radial head; RCL lateral epicondyle to the annular ligament
#    at the radial notch margins; MCL anterior bundle medial epicondyle to the sublime tubercle;
#    posterior bundle to the medial olecranon; annular ligament round the radial head between the
#    notch margins; Morrey 2000, as cited by Rahman). Each bundle's insertion is then moved along
#    the origin-insertion line so that at the initial flexion its length is
#    zero_load_length (1 + ligament_law.reference_strain) (upperlimb/elbow_model.hpp);
#  - LUCL wrapping: Rahman put small ellipsoids (diameter = ligament thickness) in series in each LUCL
#    bundle, in frictionless contact with the radial cartilage; a taut chain of such beads sliding
#    on the head settles on its shortest path, which is what the `wrap_ellipsoid` obstacle gives
#    (forces/wrapping.hpp). The obstacle is the radial head under the LUCL: the head's sphere fit
#    (11 mm) made slightly elliptical (10.5 mm anteroposterior, 11.5 mm lateral, as radial heads
#    are), plus the annular ligament the LUCL runs over (~2 mm) and half the LUCL's own thickness
#    (~1 mm): transverse radii 13.5 (Y) and 14.5 (Z) mm; along the shaft 12 mm, centred 8 mm
#    distal of the head centre (the head and the neck the annular ligament holds). None of these
#    numbers is in the documents. A cylinder is the other choice, e.g.
#    `wrap_cylinder: {body: radius, point_mm: [0, 0, 0], axis: [1, 0, 0], radius_mm: 13.9, direction: 0}`
#    (direction 0: only when the straight line cuts it; +1/-1: a fixed way round; being infinite
#    it must leave the attachments, 14.0-14.4 mm from the radius axis, outside);
#  - IOM and DRUJ: interosseous borders of radius and ulna 20 mm apart, distal oblique bundle and
#    DRUJ only in specimens 2 and 3 (specimen 1's radius was cut 8 cm from its distal end and
#    disarticulated from the DRUJ, Rahman 3.1); free length = the initial length, tension-only;
#  - masses: bone density 1600 kg/m^3 (Rahman) on typical bone volumes; inertias of slender rods;
#  - tester: hinge 300 mm above the capitellum along the humerus, universal joint 260 mm distal of
#    the sigmoid notch along the ulna (not given); ram frequency not given: 0.5 Hz.
reconstruction: "generic left elbow; see the header of this file"

at_full_extension:
  ulna_origin_in_humerus_mm: [0, 0, 20]
  radius_origin_in_humerus_mm: [0, 0, 0]

bones:
  humerus: {mass_kg: 0.25, mass_centre_mm: [150, 0, 10], principal_inertia_kg_m2: [1.8e-5, 1.9e-3, 1.9e-3]}
  ulna: {mass_kg: 0.12, mass_centre_mm: [-110, 0, 0], principal_inertia_kg_m2: [6.0e-6, 6.8e-4, 6.8e-4]}
  radius: {mass_kg: 0.10, mass_centre_mm: [-100, 0, 0], principal_inertia_kg_m2: [5.0e-6, 4.8e-4, 4.8e-4]}

tester:
  humerus_hinge_mm: [300, 0, 20]         # humerus frame
  ulna_universal_joint_mm: [-260, 0, 0]  # ulna frame
  ram_amplitude_mm: 25                   # 50 mm peak to peak (Rahman 3.1)
  rotation_amplitude_deg: 5              # +-5 deg on the bottom ram
  frequency_Hz: 0.5                      # not given by the documents
  ramp_fraction_of_period: 0.25          # amplitude brought in from rest over a quarter period
  settle_s: 0.2                          # rams still, the elbow settles under gravity first
  time_step_s: 0.001
  gravity_m_per_s2: 9.81

ligament_law:
  toe_strain: 0.03            # eps_l (Rahman eq. 3-1, 3-2)
  linear_variant_toe_strain: 1.0e-4  # eps_l of the linear variant. Rahman: 3e-11, a kink at the
                              # slack length on which Newton cycles (specimens 1 and 3 without
                              # wrapping did not converge); 1e-4 rounds it over 0.0002 strain
                              # (6 um on a 30 mm bundle), linear beyond
  damping_N_s_per_mm: 0.5    # in every spring element: ligaments, IOM, DRUJ, triceps (Rahman 3.2)
  damping_ramp_strain: 0.001  # damping brought in over strain 0..0.001 once taut (not in Rahman;
                              # a sharp onset is a jump Newton cannot step across)
  reference_strain: 0.02      # each bundle's strain at the initial flexion (placement rule above)

contact:
  cartilage_thickness_mm: 1.0
  cartilage: {stiffness_N_per_mm_n: 200, exponent: 1.5, max_damping_N_s_per_mm: 20, full_damping_depth_mm: 0.1}
  bone: {stiffness_N_per_mm_n: 500, exponent: 1.5, max_damping_N_s_per_mm: 20, full_damping_depth_mm: 0.1}
  articulations:
    humeroulnar_lateral:
      ball: {body: humerus, centre_mm: [0, 0, 15], radius_mm: 12.2}
      cavity: {body: ulna, shape: sphere, centre_mm: [0, 0, -5], clearance_mm: 0.1}
    humeroulnar_medial:
      ball: {body: humerus, centre_mm: [0, 0, 25], radius_mm: 12.2}
      cavity: {body: ulna, shape: sphere, centre_mm: [0, 0, 5], clearance_mm: 0.1}
    humeroradial:
      # Mesh alternative (reconstructed from this sphere fit, ../meshes/README.md; contact pairs
      # are tested, but the protocol with it does not converge: see that README):
      # ball: {body: humerus, centre_mm: [0, 0, 0], radius_mm: 10.0, shape: mesh, file: ../meshes/capitellum_sphere_fit_r10mm.stl}
      ball: {body: humerus, centre_mm: [0, 0, 0], radius_mm: 10.0}
      cavity: {body: radius, shape: sphere, centre_mm: [0, 0, 0], clearance_mm: 0.1}
    radioulnar_proximal:
      ball: {body: radius, centre_mm: [0, 0, 0], radius_mm: 11.0}
      cavity: {body: ulna, shape: bore, centre_mm: [0, 0, -20], axis: [1, 0, 0], clearance_mm: 0.1}
    radioulnar_distal_rim:
      ball: {body: radius, centre_mm: [-10, 0, 0], radius_mm: 11.0}
      cavity: {body: ulna, shape: bore, centre_mm: [0, 0, -20], axis: [1, 0, 0], clearance_mm: 0.1}

# Table 3.3: alpha (N/mm) and zero-load lengths (mm) of specimens 1, 2, 3. Origins in the humerus
# frame, insertions in the ulna frame (anatomical sites; see the placement rule above).
ligaments:
  aLUCL: {origin_body: humerus, origin_mm: [0, -3, -14], insertion_body: ulna, insertion_mm: [-30, 6, -33], alpha_N_per_mm: 19.0, zero_load_length_mm: [28.3, 36.4, 34.2],
          wrap_ellipsoid: {body: radius, centre_mm: [-8, 0, 0], radii_mm: [12, 13.5, 14.5]}}
  cLUCL: {origin_body: humerus, origin_mm: [1, 0, -14], insertion_body: ulna, insertion_mm: [-33, 9, -33], alpha_N_per_mm: 19.0, zero_load_length_mm: [29.8, 37.3, 36.7],
          wrap_ellipsoid: {body: radius, centre_mm: [-8, 0, 0], radii_mm: [12, 13.5, 14.5]}}
  pLUCL: {origin_body: humerus, origin_mm: [2, 3, -14], insertion_body: ulna, insertion_mm: [-36, 12, -33], alpha_N_per_mm: 19.0, zero_load_length_mm: [34.3, 38.5, 38.8],
          wrap_ellipsoid: {body: radius, centre_mm: [-8, 0, 0], radii_mm: [12, 13.5, 14.5]}}
  aMCL: {origin_body: humerus, origin_mm: [3, -2, 33], insertion_body: ulna, insertion_mm: [-20, -6, 4], alpha_N_per_mm: 24.1, zero_load_length_mm: [18.3, 25.1, 18.3]}
  cMCL: {origin_body: humerus, origin_mm: [4, 0, 33], insertion_body: ulna, insertion_mm: [-21, -3, 5], alpha_N_per_mm: 24.1, zero_load_length_mm: [19.2, 24.6, 18.0]}
  pMCL: {origin_body: humerus, origin_mm: [5, 2, 33], insertion_body: ulna, insertion_mm: [-22, 0, 6], alpha_N_per_mm: 24.1, zero_load_length_mm: [19.8, 23.6, 17.3]}
  PBAB: {origin_body: humerus, origin_mm: [2, 5, 32], insertion_body: ulna, insertion_mm: [-8, 12, 4], alpha_N_per_mm: 17.4, zero_load_length_mm: [15.5, 20.2, 14.9]}
  PBCB: {origin_body: humerus, origin_mm: [2, 7, 31], insertion_body: ulna, insertion_mm: [-4, 14, 3], alpha_N_per_mm: 17.4, zero_load_length_mm: [15.3, 19.3, 13.5]}
  PBPB: {origin_body: humerus, origin_mm: [2, 9, 30], insertion_body: ulna, insertion_mm: [0, 16, 2], alpha_N_per_mm: 17.4, zero_load_length_mm: [15.6, 22.9, 15.7]}
  aRCL: {origin_body: humerus, origin_mm: [0, -4, -14], insertion_body: ulna, insertion_mm: [-16, -11, -29], alpha_N_per_mm: 15.5, zero_load_length_mm: [18.4, 22.5, 15.2]}
  cRCL: {origin_body: humerus, origin_mm: [0, 0, -14.5], insertion_body: ulna, insertion_mm: [-18, 8, -29], alpha_N_per_mm: 15.5, zero_load_length_mm: [17.6, 21.7, 14.5]}
  pRCL: {origin_body: humerus, origin_mm: [0, 4, -14], insertion_body: ulna, insertion_mm: [-15, 12, -29], alpha_N_per_mm: 15.5, zero_load_length_mm: [18.3, 22.6, 14.2]}
  # Annular ligament: no lengths in Table 3.3; L0 from the wrapped length at the initial flexion.
  ALAB: {origin_body: ulna, origin_mm: [-6, -10, -28], insertion_body: ulna, insertion_mm: [-6, 10, -28], alpha_N_per_mm: 28.5,
         wrap_cylinder: {body: radius, point_mm: [0, 0, 0], axis: [1, 0, 0], radius_mm: 11.5, direction: 1}}
  ALPB: {origin_body: ulna, origin_mm: [-10, -10, -28], insertion_body: ulna, insertion_mm: [-10, 10, -28], alpha_N_per_mm: 28.5,
         wrap_cylinder: {body: radius, point_mm: [0, 0, 0], axis: [1, 0, 0], radius_mm: 11.5, direction: 1}}

# Table 3.4 linear springs: a on the radius (radius frame), b on the ulna (ulna frame).
springs:
  IOM_accessory_proximal: {a_body: radius, a_mm: [-55, 0, 5], b_body: ulna, b_mm: [-75, 0, -5], stiffness_N_per_mm: 18.9, specimens: [1, 2, 3]}
  IOM_accessory_distal: {a_body: radius, a_mm: [-90, 0, 5], b_body: ulna, b_mm: [-115, 0, -5], stiffness_N_per_mm: 18.9, specimens: [1, 2, 3]}
  IOM_central_proximal: {a_body: radius, a_mm: [-70, 0, 5], b_body: ulna, b_mm: [-95, 0, -5], stiffness_N_per_mm: 65.0, specimens: [1, 2, 3]}
  IOM_central_distal: {a_body: radius, a_mm: [-110, 0, 5], b_body: ulna, b_mm: [-135, 0, -5], stiffness_N_per_mm: 65.0, specimens: [1, 2, 3]}
  IOM_distal_oblique: {a_body: radius, a_mm: [-195, 0, 5], b_body: ulna, b_mm: [-170, 0, -5], stiffness_N_per_mm: 65.0, specimens: [2, 3]}
  DRUJ_dorsal: {a_body: radius, a_mm: [-222, 5, 8], b_body: ulna, b_mm: [-225, 5, -8], stiffness_N_per_mm: 13.2, specimens: [2, 3]}
  DRUJ_palmar: {a_body: radius, a_mm: [-222, -5, 8], b_body: ulna, b_mm: [-225, -5, -8], stiffness_N_per_mm: 11.0, specimens: [2, 3]}

# Triceps tendon: suture from the olecranon to the load cell on the humerus cylinder (Rahman 3.1,
# 0.2 N/mm after Tate 2012). The suture was "pulled taut": initial tension 0 unless set here.
triceps: {a_body: humerus, a_mm: [220, 22, 20], b_body: ulna, b_mm: [8, 16, -2], stiffness_N_per_mm: 0.2, specimens: [1, 2, 3], initial_tension_N: 0.0}

# Table 3.2: initial flexion and the flexion range the tester produced.
specimens:
  1: {initial_flexion_deg: 75, flexion_range_deg: [65, 82]}
  2: {initial_flexion_deg: 91, flexion_range_deg: [86, 96]}
  3: {initial_flexion_deg: 76, flexion_range_deg: [68, 83]}
