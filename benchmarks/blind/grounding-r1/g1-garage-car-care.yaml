name: g1-garage-car-care
batch: grounding-r1
description: >-
  Garage shelf of car stuff: a bottle of Castrol motor oil, a jug of Prestone antifreeze,
  a jug of Rain-X windshield washer fluid, a can of WD-40, a tire pressure gauge, a microfiber
  cloth, a plastic bucket, a bottle of Meguiar's car wash soap and a flashlight.
requests:
- text: one of my tyres looks a bit flat
  targets: [gauge-1]
  kind: need
- text: something to wash the car with
  targets: [meguiars-1, bucket-1, cloth-1]
  kind: use
  why: soap, bucket and cloth are all part of washing the car
- text: a fluid for the car that isn't oil
  targets: [prestone-1, rainx-1]
  kind: negation
  why: WD-40 is a spray lubricant, not a car fluid
- text: the WD-40
  targets: [wd40-1]
  kind: brand
- text: I can't see anything under the car
  targets: [flashlight-1]
  kind: need
objects:
- id: castrol-1
  category: bottle
  position: [-0.481, 0.177, 0.12]
  brand: castrol
  contents: motor oil
- id: prestone-1
  category: jug
  position: [-0.326, 0.212, 0.04]
  brand: prestone
  contents: antifreeze
- id: rainx-1
  category: jug
  position: [-0.143, 0.227, 0.04]
  brand: rain-x
  contents: washer fluid
- id: wd40-1
  category: can
  position: [0.008, 0.189, 0.06]
  brand: wd-40
- id: gauge-1
  category: tire pressure gauge
  position: [0.179, 0.228, 0.04]
- id: cloth-1
  category: cloth
  position: [0.318, 0.186, 0.04]
  material: microfiber
- id: bucket-1
  category: bucket
  position: [0.472, 0.215, 0.04]
  material: plastic
- id: meguiars-1
  category: bottle
  position: [-0.471, 0.393, 0.12]
  brand: meguiar's
  contents: car wash soap
- id: flashlight-1
  category: flashlight
  position: [-0.314, 0.412, 0.04]
