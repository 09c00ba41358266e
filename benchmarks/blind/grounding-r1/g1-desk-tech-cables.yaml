name: g1-desk-tech-cables
batch: grounding-r1
description: >-
  Desk with a laptop, an iPhone 12 with a cracked screen, a USB-C charging cable, a Lightning
  cable, a pair of AirPods, a Logitech mouse, an Anker power bank, a pair of wired headphones
  and a microfiber cloth for glasses.
requests:
- text: my phone is about to die
  targets: [lightning-1, anker-1]
  kind: need
  why: an iPhone 12 charges over Lightning; the USB-C cable would not fit it
- text: something to listen to music with
  targets: [airpods-1, headphones-1]
  kind: use
- text: the Logitech
  targets: [logitech-1]
  kind: brand
- text: a cable that isn't USB-C
  targets: [lightning-1]
  kind: negation
- text: something to clean my glasses
  targets: [cloth-1]
  kind: use
objects:
- id: laptop-1
  category: laptop
  position: [-0.473, 0.225, 0.01]
- id: iphone-1
  category: phone
  position: [-0.318, 0.203, 0.04]
  brand: apple
  model: iphone 12
  state: cracked
- id: usbc-1
  category: cable
  position: [-0.145, 0.186, 0.01]
  kind: usb-c
- id: lightning-1
  category: cable
  position: [-0.015, 0.226, 0.01]
  kind: lightning
- id: airpods-1
  category: earbuds
  position: [0.176, 0.208, 0.04]
  brand: airpods
- id: logitech-1
  category: mouse
  position: [0.31, 0.179, 0.04]
  brand: logitech
- id: anker-1
  category: power bank
  position: [0.498, 0.202, 0.04]
  brand: anker
- id: headphones-1
  category: headphones
  position: [-0.472, 0.42, 0.04]
  kind: wired
- id: cloth-1
  category: cloth
  position: [-0.328, 0.385, 0.04]
  material: microfiber
