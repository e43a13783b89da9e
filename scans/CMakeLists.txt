# scans/: DICOM reading (GDCM), series -> volume, the patient catalogue.
# Knows nothing of Vulkan.
