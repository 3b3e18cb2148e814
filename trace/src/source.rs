//! The MCAP records of a file in order, read in bounded pieces through the mcap crate's
//! sans-io linear reader: one chunk in memory at a time, whatever the file's size, and no
//! allocation sized by a length field of a damaged file. The trace reader and the import of
//! foreign poses both read through it.

use std::fs::File;
use std::io::{BufReader, Read};
use std::path::Path;

use mcap::records::{self, Record};
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};

pub(crate) enum Rec {
    Schema {
        id: u16,
        name: String,
        encoding: String,
        data: Vec<u8>,
    },
    Channel(records::Channel),
    Message {
        channel_id: u16,
        log_time: u64,
        data: Vec<u8>,
    },
    Metadata(records::Metadata),
    DataEnd,
    Other,
}

pub(crate) enum SourceError {
    Eof,
    Mcap(mcap::McapError),
    Io(std::io::Error),
}

pub(crate) struct Source {
    file: BufReader<File>,
    reader: LinearReader,
    /// Bytes read from the file so far.
    pub(crate) offset: u64,
    /// Whether the file ends with the closing magic. A file without it was cut while being
    /// written (a killed run, a full disk): an incomplete last record there is its end, not
    /// damage.
    finished: bool,
}

/// The magic an MCAP file opens and closes with.
const MAGIC: &[u8; 8] = b"\x89MCAP0\r\n";

/// Whether `file` ends with the closing magic; leaves it at its start.
fn ends_with_magic(file: &mut File) -> bool {
    use std::io::{Seek, SeekFrom};
    let mut tail = [0u8; 8];
    let ok = file.seek(SeekFrom::End(-8)).is_ok() && file.read_exact(&mut tail).is_ok();
    let rewound = file.seek(SeekFrom::Start(0)).is_ok();
    ok && rewound && &tail == MAGIC
}

/// Largest single read (bytes): memory grows with data actually present, not with a length
/// field read from a damaged file.
pub(crate) const MAX_READ: usize = 1 << 20;

/// Largest record or chunk accepted (bytes).
pub(crate) const RECORD_LIMIT: usize = 512 << 20;

impl Source {
    pub(crate) fn new(mut file: File) -> Self {
        let finished = ends_with_magic(&mut file);
        let options = LinearReaderOptions::default()
            .with_prevalidate_chunk_crcs(true)
            .with_record_length_limit(RECORD_LIMIT);
        Self {
            file: BufReader::with_capacity(1 << 16, file),
            reader: LinearReader::new_with_options(options),
            offset: 0,
            finished,
        }
    }

    /// The next record, owned; `Ok(None)` at a clean end of file.
    pub(crate) fn next(&mut self) -> Result<Option<Rec>, SourceError> {
        loop {
            let event = match self.reader.next_event() {
                None => return Ok(None),
                Some(Err(mcap::McapError::UnexpectedEof)) => return Err(SourceError::Eof),
                Some(Err(_)) if !self.finished => return Err(SourceError::Eof),
                Some(Err(e)) => return Err(SourceError::Mcap(e)),
                Some(Ok(e)) => e,
            };
            match event {
                LinearReadEvent::ReadRequest(need) => {
                    let want = need.clamp(1, MAX_READ);
                    let n = loop {
                        match self.file.read(self.reader.insert(want)) {
                            Ok(n) => break n,
                            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                            Err(e) => return Err(SourceError::Io(e)),
                        }
                    };
                    self.reader.notify_read(n);
                    self.offset += n as u64;
                }
                LinearReadEvent::Record { opcode, data } => {
                    let rec = match mcap::parse_record(opcode, data) {
                        Ok(rec) => rec,
                        Err(_) if !self.finished => return Err(SourceError::Eof),
                        Err(e) => return Err(SourceError::Mcap(e)),
                    };
                    return Ok(Some(match rec {
                        Record::Schema { header, data } => Rec::Schema {
                            id: header.id,
                            name: header.name,
                            encoding: header.encoding,
                            data: data.into_owned(),
                        },
                        Record::Channel(c) => Rec::Channel(c),
                        Record::Message { header, data } => Rec::Message {
                            channel_id: header.channel_id,
                            log_time: header.log_time,
                            data: data.into_owned(),
                        },
                        Record::Metadata(m) => Rec::Metadata(m),
                        Record::DataEnd(_) => Rec::DataEnd,
                        _ => Rec::Other,
                    }));
                }
            }
        }
    }
}

/// The summary section of a complete file (seeking to it; `None` for a truncated or damaged
/// file, which is then read from the start only).
pub(crate) fn read_summary(path: &Path) -> Option<mcap::Summary> {
    use mcap::sans_io::summary_reader::{SummaryReadEvent, SummaryReader, SummaryReaderOptions};
    use std::io::Seek;
    let mut f = File::open(path).ok()?;
    let size = f.metadata().ok()?.len();
    let mut r = SummaryReader::new_with_options(
        SummaryReaderOptions::default()
            .with_file_size(size)
            .with_record_length_limit(RECORD_LIMIT),
    );
    while let Some(event) = r.next_event() {
        match event.ok()? {
            SummaryReadEvent::ReadRequest(n) => {
                let got = f.read(r.insert(n.clamp(1, MAX_READ))).ok()?;
                r.notify_read(got);
            }
            SummaryReadEvent::SeekRequest(to) => {
                let pos = f.seek(to).ok()?;
                r.notify_seeked(pos);
            }
        }
    }
    r.finish()
}
