# An octree map serialised into a message. Only the type is needed here (the CARIC baseline includes
# the generated header and sends none); the fields are the usual ones of an octomap message.
Header header

# true: only the occupancy bits of the tree (compact binary form); false: the full tree with each
# node's data
bool binary

# the class name of the serialised tree, e.g. "OcTree"
string id

# the edge length of the smallest voxel, in metres
float64 resolution

# the serialised tree
int8[] data
