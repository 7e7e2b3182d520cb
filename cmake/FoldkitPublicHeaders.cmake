# The headers `cmake --install` puts under include/foldkit/<stage>/: each stage's entry points,
# their Options/Result structs and the mesh and net types, plus every foldkit header those
# include (an installed header must never include one that is not installed; the test
# install.headers_alone compiles each installed header on its own against the installed
# package). The rest (helpers of one stage, Cairo canvases, CGAL guards) stays internal.
set(FOLDKIT_PUBLIC_HEADERS
  # shared by every stage: exceptions, progress and cancellation
  foldkit/error.hpp
  foldkit/progress.hpp
  foldkit/stop.hpp
  foldkit/geometry/vec.hpp
  # mesh: load, prepare (repair, part, wrap, simplify), generated shapes
  foldkit/mesh/triangle_mesh.hpp
  foldkit/mesh/load_mesh.hpp
  foldkit/mesh/decode_image.hpp
  foldkit/mesh/prepare_model.hpp
  foldkit/mesh/prepare_mesh.hpp
  foldkit/mesh/select_part.hpp
  foldkit/mesh/wrap_mesh.hpp
  foldkit/mesh/simplify_mesh.hpp
  foldkit/mesh/shape_distance.hpp
  foldkit/mesh/find_self_intersections.hpp
  foldkit/mesh/triangle_angles.hpp
  foldkit/mesh/mesh_topology.hpp
  foldkit/mesh/shape_generators.hpp
  # net: the net type, its file, simple nets
  foldkit/net/net.hpp
  foldkit/net/net_file.hpp
  foldkit/net/build_net.hpp
  foldkit/net/spanning_tree.hpp
  foldkit/net/flat_overlap.hpp
  # fold: the certified checker, exports
  foldkit/fold/certify_path.hpp
  foldkit/fold/articulated_net.hpp
  foldkit/fold/triangle_distance.hpp
  foldkit/fold/export_net.hpp
  # unfold: the certified search
  foldkit/unfold/unfold.hpp
  foldkit/unfold/slit_leaves.hpp
  foldkit/unfold/unfolder.hpp
  # learn: the founding paper's genetic unfolder
  foldkit/learn/genetic_unfolder.hpp
  # simulate: Bullet hinge simulation
  foldkit/simulate/simulate_net.hpp
  # layout and render: sheets, the layout file, PDF/SVG/PNG
  foldkit/layout/layout_net.hpp
  foldkit/layout/layout_result.hpp
  foldkit/layout/layout_to_json.hpp
  foldkit/layout/paper_size.hpp
  foldkit/render/render_layout.hpp
  # kit: lesson kits
  foldkit/kit/kit_spec.hpp
  foldkit/kit/read_kit_spec.hpp
  foldkit/kit/make_kit.hpp
  foldkit/kit/make_kit_model.hpp
  foldkit/kit/write_kit_pdf.hpp)
# From plotter/include (foldkit_plotter), included by the kit's headers.
set(FOLDKIT_PUBLIC_PLOTTER_HEADERS
  foldkit/plotter/material.hpp
  foldkit/plotter/silhouette_model.hpp)
