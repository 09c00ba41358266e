name: g1-bathroom-sink-morning
batch: grounding-r1
description: >-
  By the bathroom sink: a can of Gillette shaving foam, a disposable razor, a bottle of Listerine
  mouthwash, a tube of Crest toothpaste, a green toothbrush, a hairbrush, a wet hand towel
  and a dry bath towel.
requests:
- text: a towel that isn't wet
  targets: [bathtowel-1]
  kind: negation
- text: my breath smells awful
  targets: [listerine-1, crest-1, toothbrush-1]
  kind: need
  why: mouthwash, or toothpaste and toothbrush; all help
- text: the Crest
  targets: [crest-1]
  kind: brand
- text: something sharp
  targets: [razor-1]
  kind: property
- text: it's soaking wet, can you give it to me so I can hang it up?
  targets: [handtowel-1]
  kind: reference
  why: the only wet thing is the hand towel
objects:
- id: gillette-1
  category: can
  position: [-0.485, 0.188, 0.06]
  brand: gillette
  contents: shaving foam
- id: razor-1
  category: razor
  position: [-0.34, 0.189, 0.04]
  kind: disposable
- id: listerine-1
  category: bottle
  position: [-0.153, 0.219, 0.12]
  brand: listerine
  contents: mouthwash
- id: crest-1
  category: tube
  position: [0.001, 0.171, 0.02]
  brand: crest
  contents: toothpaste
- id: toothbrush-1
  category: toothbrush
  position: [0.151, 0.229, 0.04]
  color: green
- id: hairbrush-1
  category: hairbrush
  position: [0.312, 0.174, 0.04]
- id: handtowel-1
  category: towel
  position: [0.491, 0.181, 0.04]
  kind: hand towel
  state: wet
- id: bathtowel-1
  category: towel
  position: [-0.484, 0.399, 0.04]
  kind: bath towel
  state: dry
