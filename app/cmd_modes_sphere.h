/* diskimpact modes --body sphere (app/cmd_modes_sphere.c): the 3D sphere's
 * mode table.  cmd_modes() hands over with
 *   if (cmd_modes_wants_sphere(argc, argv)) return cmd_modes_sphere(argc, argv); */
#ifndef DI_APP_CMD_MODES_SPHERE_H
#define DI_APP_CMD_MODES_SPHERE_H

/* 1 when argv holds --body sphere (or --body=sphere). */
int cmd_modes_wants_sphere(int argc, char **argv);
int cmd_modes_sphere(int argc, char **argv);

#endif
