#!/bin/sh
# `aimloop realism` over every corner-labelled real set in ../shared/realdata (docs/realism.md).
# Usage: tools/realism_all.sh OUT_DIR [extra aimloop realism options, e.g. --set key=value]
# The realistic camera model is base.yaml's default; it is set here too, explicitly.
set -e
out=${1:?usage: tools/realism_all.sh OUT_DIR [options]}
shift
R=../shared/realdata
L=tests/data/realdata_labels
N=tests/data/realism/nominal_8mm_1-1.8in.yaml
exec build/bin/aimloop realism \
  --name pylabel_outpost --real $R/pylabel_outpost/resources/test_dataset/images \
  --labels $R/pylabel_outpost/resources/test_dataset/labels --format pylabel --calib $N \
  --lighting bright_hall \
  --name rmoss --real $R/rmoss --labels $L/rmoss --format sjtu4pt \
  --calib $R/rmoss/image_cam_calibration.yaml --lighting bright_hall \
  --name irmv --real $R/irmv --labels $L/irmv --format sjtu4pt --calib $N --lighting dim_hall \
  --name rm_auto_aim_docs --real $R/rm_auto_aim_docs --labels $L/rm_auto_aim_docs \
  --format sjtu4pt --calib $N --lighting dim_hall \
  --name neurons_rgb --real $R/neurons_rgb/JPEGImages --labels $L/neurons_rgb --format sjtu4pt \
  --calib $N --lighting dim_hall \
  --name koala --real $R/koala_ai_challenge/src/images/training/200each --labels $L/koala \
  --format sjtu4pt --calib $N --lighting dim_hall \
  --set camera.model=realistic --out "$out" "$@"
