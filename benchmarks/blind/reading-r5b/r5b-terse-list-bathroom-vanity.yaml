name: r5b-terse-list-bathroom-vanity
batch: "reading-r5b"
style: "terse-list"
description: >
  green toothbrush, purple toothbrush, toothpaste, a bar of soap, two folded
  towels, comb, a razor, jar of cotton buds
requests:
  - text: toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: the purple toothbrush
    targets: [toothbrush-2]
  - text: give me a towel
    targets: [towel-1, towel-2]
  - text: the razor
    targets: [razor-1]
  - text: cotton buds
    targets: [jar-1]
  - text: the comb
    targets: [comb-1]
objects:
  - {id: toothbrush-1, category: toothbrush, position: [-0.35, 0.20, 0.01], color: green}
  - {id: toothbrush-2, category: toothbrush, position: [-0.30, 0.20, 0.01], color: purple}
  - {id: toothpaste-1, category: toothpaste, position: [-0.22, 0.22, 0.02]}
  - {id: soap-1, category: soap, position: [-0.05, 0.30, 0.02]}
  - {id: towel-1, category: towel, position: [0.20, 0.15, 0.03], state: folded}
  - {id: towel-2, category: towel, position: [0.38, 0.15, 0.03], state: folded}
  - {id: comb-1, category: comb, position: [0.05, 0.12, 0.01]}
  - {id: razor-1, category: razor, position: [0.10, 0.30, 0.01]}
  - {id: jar-1, category: jar, position: [0.30, 0.40, 0.06], contents: cotton buds}
