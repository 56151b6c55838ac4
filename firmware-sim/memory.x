/* QEMU mps2-an386 (ARM Cortex-M4 FPGA image AN386), as QEMU models it:
 * ZBT SSRAM1 at 0x0000_0000 (4 MiB) is the code memory the vector table is
 * fetched from; ZBT SSRAM2/3 at 0x2000_0000 (4 MiB) is data RAM.
 * The 64 KiB flash budget of the f32 build is checked by the host test, not
 * here, so the f64 build (which is over budget by design) still links. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
