name: r11b-child-kidsroom
batch: "reading-r11b"
style: "child"
description: >
  On my table there is my pink unicorn. Her name is Sparkle. I have four crayons and the blue
  one is broke because my brother sat on it and he didnt even say sorry. The other ones are
  red and yellow and green. My drawing of our cat is there too and its the best one I did.
  There is a apple juice box and I didnt finish it yet so dont throw it away. And my hair
  clip with the butterfly on.
requests:
  - text: can I have a crayon
    targets: [crayon-1, crayon-2, crayon-3, crayon-4]
  - text: the broken crayon
    targets: [crayon-1]
  - text: give me my juice
    targets: [juice-1]
  - text: where's Sparkle, pass her to me
    targets: [unicorn-1]
  - text: the butterfly clip
    targets: [clip-1]
  - text: the drawing of the cat
    targets: [drawing-1]
objects:
  - {id: unicorn-1, category: toy unicorn, position: [-0.25, 0.35, 0.08], color: pink, name: sparkle}
  - {id: crayon-1, category: crayon, position: [0.05, 0.15, 0.005], color: blue, state: broken}
  - {id: crayon-2, category: crayon, position: [0.1, 0.17, 0.005], color: red}
  - {id: crayon-3, category: crayon, position: [0.14, 0.12, 0.005], color: yellow}
  - {id: crayon-4, category: crayon, position: [0.18, 0.16, 0.005], color: green}
  - {id: drawing-1, category: drawing, position: [0.0, 0.3, 0.001], subject: cat}
  - {id: juice-1, category: juice box, position: [0.3, 0.35, 0.05], flavor: apple, state: not finished}
  - {id: clip-1, category: hair clip, position: [-0.3, 0.1, 0.01], pattern: butterfly}
