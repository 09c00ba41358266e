name: r10a-child-cookies
batch: "reading-r10a"
style: "child"
description: >
  We made cookies with Grandpa!! They are on the tray and there is six. Three got chocolate
  chips and three are plain and one of the chocolate ones is broke cause Max dropped it.
  Theres the big bowl and its all messy with a wooden spoon in it. And the star cutter thing
  and the rolling pin. I'm not allowed a cookie til after dinner.
requests:
  - text: a chocolate chip cookie
    targets: [cookie-1, cookie-2, cookie-3]
  - text: the broken cookie
    targets: [cookie-2]
  - text: can I have a plain one
    targets: [cookie-4, cookie-5, cookie-6]
  - text: the star cutter
    targets: [cutter-1]
  - text: rolling pin please
    targets: [pin-1]
  - text: the wooden spoon
    targets: [spoon-1]
objects:
  - id: tray-1
    category: tray
    position: [0.0, 0.4, 0.01]
  - id: cookie-1
    category: cookie
    position: [-0.08, 0.35, 0.025]
    rests_on: tray-1
    kind: chocolate chip
  - id: cookie-2
    category: cookie
    position: [0.0, 0.35, 0.025]
    rests_on: tray-1
    kind: chocolate chip
    state: broken
  - id: cookie-3
    category: cookie
    position: [0.08, 0.35, 0.025]
    rests_on: tray-1
    kind: chocolate chip
  - id: cookie-4
    category: cookie
    position: [-0.08, 0.45, 0.025]
    rests_on: tray-1
    kind: plain
  - id: cookie-5
    category: cookie
    position: [0.0, 0.45, 0.025]
    rests_on: tray-1
    kind: plain
  - id: cookie-6
    category: cookie
    position: [0.08, 0.45, 0.025]
    rests_on: tray-1
    kind: plain
  - id: bowl-1
    category: bowl
    position: [-0.38, 0.5, 0.07]
    state: messy
  - id: spoon-1
    category: spoon
    position: [-0.38, 0.5, 0.1]
    in: bowl-1
    material: wooden
  - id: cutter-1
    category: cookie cutter
    position: [0.32, 0.2, 0.01]
    shape: star
  - id: pin-1
    category: rolling pin
    position: [0.32, 0.6, 0.03]
