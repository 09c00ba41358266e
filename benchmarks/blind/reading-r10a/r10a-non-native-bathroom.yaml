name: r10a-non-native-bathroom
batch: "reading-r10a"
style: "non-native"
description: >
  Near of the sink is small table. There are two toothbrush, one red, one white, the white
  is of my son. Tube of toothpaste, almost finish. Soap yellow, it smell of lemon. The hair
  dryer also, careful it is hot, I just use. And one towel folded, and under the towel is
  my phone, I put there so it not get wet.
requests:
  - text: my son's toothbrush
    targets: [toothbrush-2]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: bring me my phone
    targets: [phone-1]
  - text: the lemon soap
    targets: [soap-1]
  - text: the towel
    targets: [towel-1]
  - text: toothpaste
    targets: [tube-1]
objects:
  - id: toothbrush-1
    category: toothbrush
    position: [-0.3, 0.4, 0.01]
    color: red
  - id: toothbrush-2
    category: toothbrush
    position: [-0.25, 0.4, 0.01]
    color: white
    owner: son
  - id: tube-1
    category: tube
    position: [-0.1, 0.25, 0.015]
    contents: toothpaste
    state: almost finished
  - id: soap-1
    category: soap
    position: [0.05, 0.45, 0.02]
    color: yellow
    scent: lemon
  - id: dryer-1
    category: hair dryer
    position: [-0.05, 0.6, 0.06]
    state: hot
  - id: phone-1
    category: phone
    position: [0.3, 0.35, 0.005]
  - id: towel-1
    category: towel
    position: [0.3, 0.35, 0.03]
    rests_on: phone-1
    state: folded
