# Schema of the config section `plot` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: Figure settings only (changing them redraws figures, nothing else).
type: object
additionalProperties: false
required: [dpi]
properties: {dpi: {type: integer, minimum: 50, maximum: 600}}
