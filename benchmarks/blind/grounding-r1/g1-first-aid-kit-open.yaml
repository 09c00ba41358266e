name: g1-first-aid-kit-open
batch: grounding-r1
description: >-
  An open first-aid kit lies on the table. Inside the kit are a roll of gauze, a pair of small
  scissors, a pair of latex gloves, an elastic bandage, a pack of antiseptic wipes, a tube
  of Cortizone-10 anti-itch cream, a bottle of hydrogen peroxide and an EpiPen. Next to the
  kit is a bag of ice.
requests:
- text: I got stung by a bee and I'm allergic
  targets: [epipen-1]
  kind: need
- text: something to clean a cut
  targets: [wipes-1, peroxide-1]
  kind: use
  why: the antiseptics; gauze is for dressing the cut afterwards
- text: these mosquito bites are driving me mad, they itch so much
  targets: [cream-1]
  kind: need
  why: the anti-itch cream; ice helps a little but is not what most would bring
- text: something cold
  targets: [ice-1]
  kind: property
- text: something for my headache
  targets: []
  kind: need
  why: the kit holds no painkillers
objects:
- id: kit-1
  category: first-aid kit
  position: [0.0, 0.4, 0.04]
  state: open
- id: gauze-1
  category: gauze
  position: [-0.12, 0.45, 0.05]
  in: kit-1
  kind: roll
- id: scissors-1
  category: scissors
  position: [-0.05, 0.35, 0.045]
  in: kit-1
  size: small
- id: gloves-1
  category: gloves
  position: [0.05, 0.45, 0.045]
  in: kit-1
  material: latex
- id: elastic-1
  category: bandage
  position: [0.12, 0.35, 0.05]
  in: kit-1
  kind: elastic
- id: wipes-1
  category: pack
  position: [-0.12, 0.33, 0.045]
  in: kit-1
  contents: antiseptic wipes
- id: cream-1
  category: tube
  position: [0.0, 0.45, 0.045]
  in: kit-1
  brand: cortizone-10
  contents: anti-itch cream
- id: peroxide-1
  category: bottle
  position: [0.12, 0.46, 0.06]
  in: kit-1
  contents: hydrogen peroxide
- id: epipen-1
  category: epipen
  position: [0.05, 0.33, 0.045]
  in: kit-1
  brand: epipen
- id: ice-1
  category: bag
  position: [0.35, 0.4, 0.03]
  contents: ice
  temperature: cold
