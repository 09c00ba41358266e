name: "r2-rows-baubles"
batch: "reading-r2"
style: "rows-grids"
description: "Ten Christmas baubles in a single row along the front of the craft table. Counting from the left, the third and the sixth are gold and the rest are silver. The last one on the right has a crack in it. Behind the row there's a spool of ribbon and a hot glue gun."
requests:
  - text: "a gold bauble"
    targets: ["bauble-03", "bauble-06"]
  - text: "the cracked one"
    targets: ["bauble-10"]
  - text: "the fourth bauble from the left"
    targets: ["bauble-04"]
  - text: "a silver bauble"
    targets: ["bauble-01", "bauble-02", "bauble-04", "bauble-05", "bauble-07", "bauble-08", "bauble-09", "bauble-10"]
objects:
  - id: "bauble-01"
    category: "bauble"
    position: [-0.45, 0.18, 0.035]
    color: "silver"
  - id: "bauble-02"
    category: "bauble"
    position: [-0.35, 0.18, 0.035]
    color: "silver"
  - id: "bauble-03"
    category: "bauble"
    position: [-0.25, 0.18, 0.035]
    color: "gold"
  - id: "bauble-04"
    category: "bauble"
    position: [-0.15, 0.18, 0.035]
    color: "silver"
  - id: "bauble-05"
    category: "bauble"
    position: [-0.05, 0.18, 0.035]
    color: "silver"
  - id: "bauble-06"
    category: "bauble"
    position: [0.05, 0.18, 0.035]
    color: "gold"
  - id: "bauble-07"
    category: "bauble"
    position: [0.15, 0.18, 0.035]
    color: "silver"
  - id: "bauble-08"
    category: "bauble"
    position: [0.25, 0.18, 0.035]
    color: "silver"
  - id: "bauble-09"
    category: "bauble"
    position: [0.35, 0.18, 0.035]
    color: "silver"
  - id: "bauble-10"
    category: "bauble"
    position: [0.45, 0.18, 0.035]
    color: "silver"
    state: "cracked"
  - id: "spool-1"
    category: "spool"
    position: [-0.1, 0.5, 0.02]
    contents: "ribbon"
  - id: "gun-1"
    category: "glue gun"
    position: [0.15, 0.5, 0.05]
    kind: "hot"
