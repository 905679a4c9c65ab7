format: planbench-experiment/1
name: inc
description: an include of a missing file
seeds: 1
include: [other.yaml]
