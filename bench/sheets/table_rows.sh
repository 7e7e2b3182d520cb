# Issue 16's table rows, "MODEL SIZE_MM" (the model's largest extent on paper; "shared:" paths are
# under ../shared/models). Sourced by sheets_table.sh and bench/blender/paper_model.sh, so that
# both tools are measured on the same rows.
# shellcheck disable=SC2034
table_rows=(
  "examples/organs/heart.obj 110" "examples/organs/kidney.obj 100" "examples/organs/stomach.obj 110"
  "examples/organs/lung.obj 110" "examples/organs/liver.obj 60" "examples/organs/brain.obj 90"
  "shared:paper/bunny-128.off 120" "shared:classic/sphere.off 120" "shared:classic/star.off 120"
  "shared:paper/bunny-128.off 200"
)

# Sets `model`, `size`, `path` (the file; ROOT and SHARED must be set) and `name` (for outputs)
# from one row.
read_table_row() {
  read -r model size <<<"$1"
  case $model in shared:*) path=$SHARED/${model#shared:} ;; *) path=$ROOT/$model ;; esac
  name=$(basename "$model" | sed 's/\.[^.]*$//')-$size
}
