# A matrix name with a control character (it reached junit.xml raw: invalid XML).
name: "x\u0001"
catalog: .
scenarios: [climb-payload]
controllers: [dob]
